      SUBROUTINE SOL4CK(PRM, IOPT, IERR)
C-----------------------------------------------------------------------
C     Purpose: check the parameters and options of the 4-node solid
C     quad SOL4Q (see SOL4Q for their meaning).
C
C     PRM(8)     (I)  rho0, E, nu, eta, bx, by, C01 (Mooney-Rivlin
C                     only), spare (slots in SOLPAR.inc)             [*]
C     IOPT(8)    (I)  material, geometry, formulation, spare (0)     [-]
C     IERR       (O)  0 ok; 2 an IOPT entry out of range (spares must
C                     be 0); 3 a PRM entry out of range: rho0 < 0,
C                     E <= 0, eta < 0, nu outside (-1, 0.5) for the
C                     formulations 0 and 1, nu /= 0.5 for the
C                     incompressible formulation 2, Mooney-Rivlin
C                     with C01 outside [0, mu/2]                     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION PRM(NSPRM)
      INTEGER IOPT(NSOPT), IERR
      DOUBLE PRECISION ZERO, HALF, ONE, TWO
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, ONE = 1.0D0, TWO = 2.0D0)
C     Allowed range of each IOPT entry.
      INTEGER IOLO(NSOPT), IOHI(NSOPT)
      PARAMETER (IOLO = (/IMSVK, IGPLAN, IFDISP, 0, 0, 0, 0, 0/))
      PARAMETER (IOHI = (/IMLAST, IGAXI, IFINC, 0, 0, 0, 0, 0/))
      DOUBLE PRECISION RHO0, YOUNG, PNU, ETA, C01
      INTEGER I
C
      IERR = 0
      DO I = 1, NSOPT
         IF (IOPT(I) .LT. IOLO(I) .OR. IOPT(I) .GT. IOHI(I)) IERR = 2
      END DO
      IF (IERR .NE. 0) RETURN
      RHO0 = PRM(IPRHO)
      YOUNG = PRM(IPYNG)
      PNU = PRM(IPNU)
      ETA = PRM(IPETA)
C     Written so that NaN parameters fail too.
      IF (.NOT. (RHO0 .GE. ZERO .AND. YOUNG .GT. ZERO
     &    .AND. ETA .GE. ZERO)) IERR = 3
      IF (IOPT(IOFRM) .EQ. IFINC) THEN
         IF (.NOT. (PNU .EQ. HALF)) IERR = 3
      ELSE
         IF (.NOT. (PNU .GT. -ONE .AND. PNU .LT. HALF)) IERR = 3
      END IF
C     Mooney-Rivlin: 0 <= C01 <= mu/2, so that C10 = mu/2 - C01 >= 0.
      IF (IERR .EQ. 0 .AND. IOPT(IOMAT) .EQ. IMMR) THEN
         C01 = PRM(IPLAW)
         IF (.NOT. (C01 .GE. ZERO .AND.
     &       C01 .LE. YOUNG/(TWO*TWO*(ONE + PNU)))) IERR = 3
      END IF
      RETURN
      END
