      SUBROUTINE FLHFLO(VG, DNX, HFALL, RHO, AMU, H, DHDV)
C-----------------------------------------------------------------------
C     Purpose: element length in the flow direction at a Gauss point,
C     h = 2 |v| / sum_a |v . grad N_a|, and its derivative with
C     respect to the Gauss-point velocity (element-size option 3 of
C     FLU4Q). Where the element Reynolds number rho |v| HFALL / mu is
C     below REMIN the direction is undefined and H = HFALL, DHDV = 0.
C
C     VG(2)      (I)  velocity at the Gauss point                  [m/s]
C     DNX(2,4)   (I)  physical shape-function derivatives          [1/m]
C     HFALL      (I)  fall-back element size (option 2)              [m]
C     RHO        (I)  density                                   [kg/m^3]
C     AMU        (I)  dynamic viscosity (> 0)                     [Pa s]
C     H          (O)  element length in the flow direction           [m]
C     DHDV(2)    (O)  dH/dVG                                         [s]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION VG(2), DNX(2,4), HFALL, RHO, AMU, H, DHDV(2)
C     Element Reynolds number below which the fall-back size is used.
      DOUBLE PRECISION REMIN, ZERO, ONE, TWO
      PARAMETER (REMIN = 1.0D-8, ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0)
      DOUBLE PRECISION VN, S, VDN, SG(2)
      INTEGER IA
C
      VN = SQRT(VG(1)**2 + VG(2)**2)
      S = ZERO
      SG(1) = ZERO
      SG(2) = ZERO
      DO IA = 1, 4
         VDN = VG(1)*DNX(1,IA) + VG(2)*DNX(2,IA)
         S = S + ABS(VDN)
         SG(1) = SG(1) + SIGN(ONE, VDN)*DNX(1,IA)
         SG(2) = SG(2) + SIGN(ONE, VDN)*DNX(2,IA)
      END DO
      IF (RHO*VN*HFALL .LE. REMIN*AMU .OR. S .LE. ZERO) THEN
         H = HFALL
         DHDV(1) = ZERO
         DHDV(2) = ZERO
         RETURN
      END IF
      H = TWO*VN/S
      DHDV(1) = TWO*VG(1)/(VN*S) - H*SG(1)/S
      DHDV(2) = TWO*VG(2)/(VN*S) - H*SG(2)/S
      RETURN
      END
