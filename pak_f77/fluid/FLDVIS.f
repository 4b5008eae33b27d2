      SUBROUTINE FLDVIS(IVISC, AMU, RINV, SN, DNX, D2NX, DM)
C-----------------------------------------------------------------------
C     Purpose: matrix of the strong viscous operator div(visc) at a
C     Gauss point, div(visc)_i = sum_b sum_j DM(i,j,b) v_j(node b).
C     Laplacian form: mu Lap v; stress form: mu (Lap v + grad div v).
C     Axisymmetric (RINV = 1/r, x axial, y radial), cylindrical
C     components without swirl:
C       Lap v_x = v_x,xx + v_x,yy + v_x,y/r
C       Lap v_y = v_y,xx + v_y,yy + v_y,y/r - v_y/r^2
C       div v   = v_x,x + v_y,y + v_y/r, so
C       d(div v)/dx = v_x,xx + v_y,xy + v_y,x/r
C       d(div v)/dy = v_x,xy + v_y,yy + v_y,y/r - v_y/r^2.
C     Planar: RINV = 0 removes every hoop term.
C
C     IVISC      (I)  0 Laplacian form, 1 stress form                [-]
C     AMU        (I)  dynamic viscosity                           [Pa s]
C     RINV       (I)  1/r (axisymmetric) or 0 (planar)             [1/m]
C     SN(4)      (I)  shape functions                                [-]
C     DNX(2,4)   (I)  dN/dx, dN/dy                                 [1/m]
C     D2NX(3,4)  (I)  d2N/dx2, d2N/dy2, d2N/dxdy                 [1/m^2]
C     DM(2,2,4)  (O)  operator matrix per node                [Pa s/m^2]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER IVISC
      DOUBLE PRECISION AMU, RINV, SN(4), DNX(2,4), D2NX(3,4)
      DOUBLE PRECISION DM(2,2,4)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION ALAP, HOOPR
      INTEGER IB
C
      DO IB = 1, 4
C        Scalar Laplacian, and the hoop parts of the vector Laplacian.
         ALAP = D2NX(1,IB) + D2NX(2,IB) + DNX(2,IB)*RINV
         HOOPR = SN(IB)*RINV**2
         DM(1,1,IB) = AMU*ALAP
         DM(1,2,IB) = ZERO
         DM(2,1,IB) = ZERO
         DM(2,2,IB) = AMU*(ALAP - HOOPR)
         IF (IVISC .EQ. 1) THEN
C           grad div v
            DM(1,1,IB) = DM(1,1,IB) + AMU*D2NX(1,IB)
            DM(1,2,IB) = DM(1,2,IB) + AMU*(D2NX(3,IB) + DNX(1,IB)*RINV)
            DM(2,1,IB) = DM(2,1,IB) + AMU*D2NX(3,IB)
            DM(2,2,IB) = DM(2,2,IB)
     &                 + AMU*(D2NX(2,IB) + DNX(2,IB)*RINV - HOOPR)
         END IF
      END DO
      RETURN
      END
