      SUBROUTINE SOLVSQ(B, RDET, INCOMP, IAXI, VR, C)
C-----------------------------------------------------------------------
C     Purpose: the left stretch V = sqrt(b) of a left Cauchy-Green
C     tensor, in the form SOL4QR takes as reference stretch (SOLVCK):
C     in-plane block the closed-form root (b + d I)/sqrt(tr b + 2 d),
C     d = sqrt(det b_2D), made exactly symmetric; third component
C     sqrt(b33); couplings zero. Incompressible: V scaled by c to det
C     V = 1 (axisymmetric: all of V, c = det(V)^(-1/3), which keeps
C     the isochoric part of b; plane strain: the in-plane block, c =
C     det(V_2D)^(-1/2), the out-of-plane stretch staying 1); else c = 1.
C
C     B(3,3)     (I)  b, symmetric positive definite                 [-]
C     RDET       (I)  sqrt of the det of its in-plane block          [-]
C     INCOMP     (I)  1 scale to det V = 1, 0 not                    [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     VR(3,3)    (O)  V                                              [-]
C     C          (O)  the factor applied                             [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION B(3,3), RDET, VR(3,3), C
      INTEGER INCOMP, IAXI
      DOUBLE PRECISION ZERO, HALF, ONE, TWO, THREE
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, ONE = 1.0D0, TWO = 2.0D0)
      PARAMETER (THREE = 3.0D0)
      INTEGER IAXSYM, INCYES
      PARAMETER (IAXSYM = 1, INCYES = 1)
      DOUBLE PRECISION S, OFF, DET2
      INTEGER I, J
C
      S = SQRT(B(1,1) + B(2,2) + TWO*RDET)
      OFF = HALF*(B(1,2) + B(2,1))/S
      DO J = 1, 3
         DO I = 1, 3
            VR(I,J) = ZERO
         END DO
      END DO
      VR(1,1) = (B(1,1) + RDET)/S
      VR(2,2) = (B(2,2) + RDET)/S
      VR(1,2) = OFF
      VR(2,1) = OFF
      VR(3,3) = SQRT(B(3,3))
      C = ONE
      IF (INCOMP .NE. INCYES) RETURN
      DET2 = VR(1,1)*VR(2,2) - VR(1,2)*VR(2,1)
      IF (IAXI .EQ. IAXSYM) THEN
         C = (DET2*VR(3,3))**(-ONE/THREE)
         DO J = 1, 3
            DO I = 1, 3
               VR(I,J) = C*VR(I,J)
            END DO
         END DO
      ELSE
         C = ONE/SQRT(DET2)
         DO J = 1, 2
            DO I = 1, 2
               VR(I,J) = C*VR(I,J)
            END DO
         END DO
      END IF
      RETURN
      END
