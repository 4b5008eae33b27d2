      SUBROUTINE FLU4CK(PRM, IOPT, IERR)
C-----------------------------------------------------------------------
C     Purpose: check the parameters and options of the 4-node fluid
C     quad FLU4Q (see FLU4Q for their meaning).
C
C     PRM(8)     (I)  rho, mu, dt, tau_scale, C_I, spare             [*]
C     IOPT(8)    (I)  element options                                [-]
C     IERR      (O) 0 ok; 2 an IOPT entry out of range; 3 a PRM entry
C                   out of range (rho < 0, mu <= 0, dt < 0,
C                   tau_scale < 0 or C_I < 0)                      [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'FLUPAR.inc'
      DOUBLE PRECISION PRM(NFPRM)
      INTEGER IOPT(NFOPT), IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C     Allowed range of each IOPT entry.
      INTEGER IOLO(NFOPT), IOHI(NFOPT)
      PARAMETER (IOLO = (/0, 0, 0, 1, 0, 0, 0, 0/))
      PARAMETER (IOHI = (/1, 1, 1, 3, 1, 1, 1, 3/))
      INTEGER I
C
      IERR = 0
      DO I = 1, NFOPT
         IF (IOPT(I) .LT. IOLO(I) .OR. IOPT(I) .GT. IOHI(I)) IERR = 2
      END DO
      IF (IOPT(KONG) .EQ. 1) IERR = 2
      IF (IERR .NE. 0) RETURN
      IF (PRM(KPRHO) .LT. ZERO .OR. PRM(KPMU) .LE. ZERO
     &    .OR. PRM(KPDT) .LT. ZERO .OR. PRM(KPTAU) .LT. ZERO
     &    .OR. PRM(KPCI) .LT. ZERO) IERR = 3
      RETURN
      END
