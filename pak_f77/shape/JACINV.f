      SUBROUTINE JACINV(XJ, AI, DETJ, IERR)
C-----------------------------------------------------------------------
C     Purpose: determinant and inverse of the 2x2 Jacobian
C     J(i,k) = dx_i/dxi_k of an isoparametric map at one point, with
C     the degeneracy test shared by JAC4Q and JAC9Q.
C
C     XJ(2,2)    (I)  Jacobian dx_i/dxi_k                            [m]
C     AI(2,2)    (O)  inverse, AI(k,i) = dxi_k/dx_i                [1/m]
C     DETJ       (O)  det J                                        [m^2]
C     IERR       (O)  0 ok, 1 det J <= DETTOL*|J|^2 (inverted or
C                     degenerate map); DETJ and AI are then zero     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XJ(2,2), AI(2,2), DETJ
      INTEGER IERR
C     Relative threshold on det J below which the map is degenerate.
      DOUBLE PRECISION DETTOL, ZERO
      PARAMETER (DETTOL = 1.0D-12, ZERO = 0.0D0)
      DOUBLE PRECISION AJSQ
      INTEGER I, K
C
      IERR = 0
      DETJ = XJ(1,1)*XJ(2,2) - XJ(1,2)*XJ(2,1)
      AJSQ = XJ(1,1)**2 + XJ(1,2)**2 + XJ(2,1)**2 + XJ(2,2)**2
      IF (DETJ .LE. DETTOL*AJSQ) THEN
         IERR = 1
         DETJ = ZERO
         DO I = 1, 2
            DO K = 1, 2
               AI(K,I) = ZERO
            END DO
         END DO
         RETURN
      END IF
      AI(1,1) = XJ(2,2)/DETJ
      AI(1,2) = -XJ(1,2)/DETJ
      AI(2,1) = -XJ(2,1)/DETJ
      AI(2,2) = XJ(1,1)/DETJ
      RETURN
      END
