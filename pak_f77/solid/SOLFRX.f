      SUBROUTINE SOLFRX(XE0, XE, XI, ETA, IAXI, FR, IERR)
C-----------------------------------------------------------------------
C     Purpose: deformation gradient F_r = dx/dX_r of the 4-node solid
C     quad at one reference point, from its reference and current node
C     coordinates (x = sum N_a x_a differentiated directly, not I +
C     grad u: no cancellation for positions far from the origin).
C     F_r(3,3) is the hoop stretch r/R (axisymmetric; on the axis,
C     R = 0, the radial derivative F_r(2,2)) or 1 (plane strain);
C     the couplings (1,3), (2,3), (3,1), (3,2) are zero.
C
C     XE0(2,4)   (I)  reference node coordinates; axisymmetric:
C                     x axial, y = R radial                          [m]
C     XE(2,4)    (I)  current node coordinates                       [m]
C     XI, ETA    (I)  reference coordinates of the point             [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     FR(3,3)    (O)  F_r; zero when IERR /= 0                       [-]
C     IERR       (O)  0 ok; 1 det J0 <= 0 at the point (inverted or
C                     degenerate reference element, JAC4Q)           [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), XE(2,4), XI, ETA, FR(3,3)
      INTEGER IAXI, IERR
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
      INTEGER IAXSYM
      PARAMETER (IAXSYM = 1)
      DOUBLE PRECISION SN(4), DNXI(2,4), D2NXI(3,4), DNX(2,4)
      DOUBLE PRECISION D2NX(3,4), DET0, R0, R
      INTEGER I, J, IA
C
      CALL SHP4Q(XI, ETA, SN, DNXI, D2NXI)
      CALL JAC4Q(XE0, DNXI, D2NXI, DNX, D2NX, DET0, IERR)
      DO J = 1, 3
         DO I = 1, 3
            FR(I,J) = ZERO
         END DO
      END DO
      IF (IERR .NE. 0) RETURN
      DO J = 1, 2
         DO I = 1, 2
            DO IA = 1, 4
               FR(I,J) = FR(I,J) + XE(I,IA)*DNX(J,IA)
            END DO
         END DO
      END DO
      FR(3,3) = ONE
      IF (IAXI .EQ. IAXSYM) THEN
         R0 = ZERO
         R = ZERO
         DO IA = 1, 4
            R0 = R0 + SN(IA)*XE0(2,IA)
            R = R + SN(IA)*XE(2,IA)
         END DO
         IF (R0 .GT. ZERO) THEN
            FR(3,3) = R/R0
         ELSE
            FR(3,3) = FR(2,2)
         END IF
      END IF
      RETURN
      END
