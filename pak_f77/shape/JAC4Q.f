      SUBROUTINE JAC4Q(XE, DNXI, D2NXI, DNX, D2NX, DETJ, IERR)
C-----------------------------------------------------------------------
C     Purpose: Jacobian determinant and physical first and second
C     derivatives of the shape functions of a 4-node isoparametric
C     quadrilateral at one reference point.
C     With J(i,k) = dx_i/dxi_k:  grad N = J^-T N_,xi  and
C     N_,xx = J^-T (N_,xixi - sum_m N_,x_m x_m,xixi) J^-1.
C
C     XE(2,4)    (I)  node coordinates                               [m]
C     DNXI(2,4)  (I)  dN_a/dxi, dN_a/deta (from SHP4Q)               [-]
C     D2NXI(3,4) (I)  d2N_a/dxi2, d2N_a/deta2, d2N_a/dxideta         [-]
C     DNX(2,4)   (O)  dN_a/dx, dN_a/dy                             [1/m]
C     D2NX(3,4)  (O)  d2N_a/dx2, d2N_a/dy2, d2N_a/dxdy           [1/m^2]
C     DETJ       (O)  det J                                        [m^2]
C     IERR        (O) 0 ok, 1 det J <= DETTOL*|J|^2 (JACINV:
C                     inverted or degenerate element); outputs then
C                     zero                                         [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,4), DNXI(2,4), D2NXI(3,4)
      DOUBLE PRECISION DNX(2,4), D2NX(3,4), DETJ
      INTEGER IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION XJ(2,2), AI(2,2), XKL(2,3), AM(2,2)
      INTEGER I, K, L, IA, M
C
      IERR = 0
      DO I = 1, 2
         DO K = 1, 2
            XJ(I,K) = ZERO
            DO IA = 1, 4
               XJ(I,K) = XJ(I,K) + XE(I,IA)*DNXI(K,IA)
            END DO
         END DO
         DO M = 1, 3
            XKL(I,M) = ZERO
            DO IA = 1, 4
               XKL(I,M) = XKL(I,M) + XE(I,IA)*D2NXI(M,IA)
            END DO
         END DO
      END DO
      CALL JACINV(XJ, AI, DETJ, IERR)
      IF (IERR .NE. 0) THEN
         DO IA = 1, 4
            DNX(1,IA) = ZERO
            DNX(2,IA) = ZERO
            D2NX(1,IA) = ZERO
            D2NX(2,IA) = ZERO
            D2NX(3,IA) = ZERO
         END DO
         RETURN
      END IF
      DO IA = 1, 4
         DO I = 1, 2
            DNX(I,IA) = AI(1,I)*DNXI(1,IA) + AI(2,I)*DNXI(2,IA)
         END DO
C        Reference Hessian minus the curvature of the map.
         AM(1,1) = D2NXI(1,IA) - DNX(1,IA)*XKL(1,1) - DNX(2,IA)*XKL(2,1)
         AM(2,2) = D2NXI(2,IA) - DNX(1,IA)*XKL(1,2) - DNX(2,IA)*XKL(2,2)
         AM(1,2) = D2NXI(3,IA) - DNX(1,IA)*XKL(1,3) - DNX(2,IA)*XKL(2,3)
         AM(2,1) = AM(1,2)
         D2NX(1,IA) = ZERO
         D2NX(2,IA) = ZERO
         D2NX(3,IA) = ZERO
         DO K = 1, 2
            DO L = 1, 2
               D2NX(1,IA) = D2NX(1,IA) + AI(K,1)*AM(K,L)*AI(L,1)
               D2NX(2,IA) = D2NX(2,IA) + AI(K,2)*AM(K,L)*AI(L,2)
               D2NX(3,IA) = D2NX(3,IA) + AI(K,1)*AM(K,L)*AI(L,2)
            END DO
         END DO
      END DO
      RETURN
      END
