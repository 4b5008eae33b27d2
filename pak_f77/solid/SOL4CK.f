      SUBROUTINE SOL4CK(PRM, IOPT, IERR)
C-----------------------------------------------------------------------
C     Purpose: check the parameters and options of the 4-node solid
C     quad SOL4Q (see SOL4Q for their meaning).
C
C     PRM(8)     (I)  rho0, E, nu, eta, bx, by, spare, spare         [*]
C     IOPT(8)    (I)  material, geometry, formulation, spare (0)     [-]
C     IERR       (O)  0 ok; 2 an IOPT entry out of range (spares must
C                     be 0); 3 a PRM entry out of range: rho0 < 0,
C                     E <= 0, eta < 0, nu outside (-1, 0.5) for the
C                     formulations 0 and 1, nu /= 0.5 for the
C                     incompressible formulation 2                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION PRM(8)
      INTEGER IOPT(8), IERR
      DOUBLE PRECISION ZERO, HALF, ONE
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, ONE = 1.0D0)
C     Incompressible formulation (IOPT(3)).
      INTEGER IFINC
      PARAMETER (IFINC = 2)
C     Allowed range of each IOPT entry.
      INTEGER IOLO(8), IOHI(8)
      PARAMETER (IOLO = (/1, 0, 0, 0, 0, 0, 0, 0/))
      PARAMETER (IOHI = (/3, 1, 2, 0, 0, 0, 0, 0/))
      DOUBLE PRECISION RHO0, YOUNG, PNU, ETA
      INTEGER I
C
      IERR = 0
      DO I = 1, 8
         IF (IOPT(I) .LT. IOLO(I) .OR. IOPT(I) .GT. IOHI(I)) IERR = 2
      END DO
      IF (IERR .NE. 0) RETURN
      RHO0 = PRM(1)
      YOUNG = PRM(2)
      PNU = PRM(3)
      ETA = PRM(4)
C     Written so that NaN parameters fail too.
      IF (.NOT. (RHO0 .GE. ZERO .AND. YOUNG .GT. ZERO
     &    .AND. ETA .GE. ZERO)) IERR = 3
      IF (IOPT(3) .EQ. IFINC) THEN
         IF (.NOT. (PNU .EQ. HALF)) IERR = 3
      ELSE
         IF (.NOT. (PNU .GT. -ONE .AND. PNU .LT. HALF)) IERR = 3
      END IF
      RETURN
      END
