      SUBROUTINE JAC9Q(XE, DNXI, DNX, DETJ, IERR)
C-----------------------------------------------------------------------
C     Purpose: Jacobian determinant and physical first derivatives of
C     the shape functions of a 9-node isoparametric quadrilateral at
C     one reference point. The map x(xi) = sum_a N_a x_a is itself
C     biquadratic, so curved edges (midside nodes off the chord) and
C     an off-centre node 9 are represented exactly.
C     With J(i,k) = dx_i/dxi_k:  grad N = J^-T N_,xi.
C
C     XE(2,9)    (I)  node coordinates, SHP9Q order                  [m]
C     DNXI(2,9)  (I)  dN_a/dxi, dN_a/deta (from SHP9Q)               [-]
C     DNX(2,9)   (O)  dN_a/dx, dN_a/dy                             [1/m]
C     DETJ       (O)  det J                                        [m^2]
C     IERR       (O)  0 ok, 1 det J <= DETTOL*|J|^2 (JACINV: inverted or
C                     degenerate map at this point); DNX and DETJ
C                     are then zero                                  [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), DNXI(2,9), DNX(2,9), DETJ
      INTEGER IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION XJ(2,2), AI(2,2)
      INTEGER I, K, IA
C
      IERR = 0
      DO I = 1, 2
         DO K = 1, 2
            XJ(I,K) = ZERO
            DO IA = 1, 9
               XJ(I,K) = XJ(I,K) + XE(I,IA)*DNXI(K,IA)
            END DO
         END DO
      END DO
      CALL JACINV(XJ, AI, DETJ, IERR)
      IF (IERR .NE. 0) THEN
         DO IA = 1, 9
            DNX(1,IA) = ZERO
            DNX(2,IA) = ZERO
         END DO
         RETURN
      END IF
      DO IA = 1, 9
         DO I = 1, 2
            DNX(I,IA) = AI(1,I)*DNXI(1,IA) + AI(2,I)*DNXI(2,IA)
         END DO
      END DO
      RETURN
      END
