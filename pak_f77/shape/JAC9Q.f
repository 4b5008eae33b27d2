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
C     IERR       (O)  0 ok, 1 det J <= DETTOL*|J|^2 (inverted or
C                     degenerate map at this point); DNX and DETJ
C                     are then zero                                  [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), DNXI(2,9), DNX(2,9), DETJ
      INTEGER IERR
C     Relative threshold on det J below which the map is degenerate
C     (the same as JAC4Q's).
      DOUBLE PRECISION DETTOL, ZERO
      PARAMETER (DETTOL = 1.0D-12, ZERO = 0.0D0)
      DOUBLE PRECISION XJ(2,2), AI(2,2), AJSQ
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
      DETJ = XJ(1,1)*XJ(2,2) - XJ(1,2)*XJ(2,1)
      AJSQ = XJ(1,1)**2 + XJ(1,2)**2 + XJ(2,1)**2 + XJ(2,2)**2
      IF (DETJ .LE. DETTOL*AJSQ) THEN
         IERR = 1
         DETJ = ZERO
         DO IA = 1, 9
            DNX(1,IA) = ZERO
            DNX(2,IA) = ZERO
         END DO
         RETURN
      END IF
C     AI(k,i) = dxi_k/dx_i = (J^-1)(k,i)
      AI(1,1) = XJ(2,2)/DETJ
      AI(1,2) = -XJ(1,2)/DETJ
      AI(2,1) = -XJ(2,1)/DETJ
      AI(2,2) = XJ(1,1)/DETJ
      DO IA = 1, 9
         DO I = 1, 2
            DNX(I,IA) = AI(1,I)*DNXI(1,IA) + AI(2,I)*DNXI(2,IA)
         END DO
      END DO
      RETURN
      END
