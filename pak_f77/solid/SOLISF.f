      SUBROUTINE SOLISF(B, RDET, IAXI, C)
C-----------------------------------------------------------------------
C     Purpose: the factor c that scales a left Cauchy-Green tensor b to
C     the determinant of an isochoric one: axisymmetric det(c b) = 1
C     in 3D, c = det(b)^(-1/3); plane strain the in-plane block's det
C     1, c = 1/sqrt(det b_2D), the out-of-plane stretch staying 1.
C
C     B(3,3)     (I)  b, couplings of the third component zero       [-]
C     RDET       (I)  sqrt of the det of its in-plane block (> 0)    [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     C          (O)  the factor                                     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION B(3,3), RDET, C
      INTEGER IAXI
      DOUBLE PRECISION ONE, THREE
      PARAMETER (ONE = 1.0D0, THREE = 3.0D0)
      INTEGER IAXSYM
      PARAMETER (IAXSYM = 1)
C
      IF (IAXI .EQ. IAXSYM) THEN
         C = (RDET**2*B(3,3))**(-ONE/THREE)
      ELSE
         C = ONE/RDET
      END IF
      RETURN
      END
