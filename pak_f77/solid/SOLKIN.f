      SUBROUTINE SOLKIN(XE0, XI, ETA, IAXI, SN, BMAT, DV0, IERR)
C-----------------------------------------------------------------------
C     Purpose: reference-configuration kinematics of the 4-node solid
C     quad at one reference point: shape functions, the matrix BMAT
C     that maps the 8 nodal displacements to the 5 active components
C     of the displacement gradient, and the volume element dV0.
C     Components K = 1..5 of a 3x3 gradient: (1,1), (1,2), (2,1),
C     (2,2), (3,3); F(i,J) = delta + sum_m BMAT(K,m) u_m. Row 5 is the
C     hoop term N_a/R on u_r (axisymmetric) or zero (plane strain).
C
C     XE0(2,4)   (I)  reference node coordinates; axisymmetric:
C                     x axial, y = R radial                          [m]
C     XI, ETA    (I)  reference coordinates of the point             [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     SN(4)      (O)  shape functions at the point                   [-]
C     BMAT(5,8)  (O)  d(gradient component K)/d(dof m), dofs node-
C                     major (u1x, u1y, u2x, ...)                   [1/m]
C     DV0        (O)  reference volume element per unit reference
C                     area: det J0 (times R if axisymmetric)
C                                                          [m^2; m^3]
C     IERR       (O)  0 ok; 1 det J0 <= 0 (inverted or degenerate
C                     reference element); 4 axisymmetric with R <= 0
C                     at the point                                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION XE0(2,4), XI, ETA, SN(4), BMAT(5,8), DV0
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER IERAXI
      PARAMETER (IERAXI = 4)
      DOUBLE PRECISION DNXI(2,4), D2NXI(3,4), DNX(2,4), D2NX(3,4)
      DOUBLE PRECISION DETJ, RAD
      INTEGER IA, K, M
C
      DO M = 1, 8
         DO K = 1, 5
            BMAT(K,M) = ZERO
         END DO
      END DO
      DV0 = ZERO
      CALL SHP4Q(XI, ETA, SN, DNXI, D2NXI)
      CALL JAC4Q(XE0, DNXI, D2NXI, DNX, D2NX, DETJ, IERR)
      IF (IERR .NE. 0) RETURN
      RAD = ZERO
      DO IA = 1, 4
         RAD = RAD + SN(IA)*XE0(2,IA)
      END DO
      DO IA = 1, 4
C        F(1,1), F(1,2) from u_x; F(2,1), F(2,2) from u_y.
         BMAT(1,2*IA-1) = DNX(1,IA)
         BMAT(2,2*IA-1) = DNX(2,IA)
         BMAT(3,2*IA) = DNX(1,IA)
         BMAT(4,2*IA) = DNX(2,IA)
      END DO
      DV0 = DETJ
      IF (IAXI .EQ. IGAXI) THEN
         IF (.NOT. (RAD .GT. ZERO)) THEN
            IERR = IERAXI
            DV0 = ZERO
            RETURN
         END IF
         DO IA = 1, 4
            BMAT(5,2*IA) = SN(IA)/RAD
         END DO
         DV0 = DETJ*RAD
      END IF
      RETURN
      END
