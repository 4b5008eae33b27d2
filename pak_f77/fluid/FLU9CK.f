      SUBROUTINE FLU9CK(PRM, IOPT, IERR)
C-----------------------------------------------------------------------
C     Purpose: check the parameters and options of the 9-node
C     Q2/P1disc fluid quad FLU9Q (see FLU9Q for their meaning).
C
C     PRM(8)     (I)  rho, mu, dt, spare                             [*]
C     IOPT(8)    (I)  element options                                [-]
C     IERR       (O)  0 ok; 2 IOPT(1..3) not 0 or 1, or a reserved
C                     IOPT(4..8) not 0; 3 a PRM entry out of range
C                     (rho < 0, mu <= 0 or dt < 0)                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION PRM(8)
      INTEGER IOPT(8), IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C     Allowed range of each IOPT entry (4..8 reserved: 0).
      INTEGER IOHI(8)
      PARAMETER (IOHI = (/1, 1, 1, 0, 0, 0, 0, 0/))
      INTEGER I
C
      IERR = 0
      DO I = 1, 8
         IF (IOPT(I) .LT. 0 .OR. IOPT(I) .GT. IOHI(I)) IERR = 2
      END DO
      IF (IERR .NE. 0) RETURN
      IF (PRM(1) .LT. ZERO .OR. PRM(2) .LE. ZERO .OR. PRM(3) .LT. ZERO)
     &   IERR = 3
      RETURN
      END
