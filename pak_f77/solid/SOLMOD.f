      SUBROUTINE SOLMOD(PRM, IOPT, AMU, ABULK)
C-----------------------------------------------------------------------
C     Purpose: elastic constants of the solid material from E and nu:
C     the shear modulus and the modulus of its volumetric energy.
C     mu = E/(2(1+nu)); ABULK = lambda = E nu/((1+nu)(1-2nu)) for
C     St. Venant-Kirchhoff, kappa = E/(3(1-2nu)) for the other laws
C     (volumetric energy kappa/2 (J - 1)^2), 0
C     for the incompressible formulation (the constraint replaces the
C     volumetric energy). PRM and IOPT must have passed SOL4CK.
C
C     PRM(8)     (I)  rho0, E, nu, ... (see SOL4Q)                   [*]
C     IOPT(8)    (I)  material, geometry, formulation (see SOL4Q)    [-]
C     AMU        (O)  shear modulus mu                              [Pa]
C     ABULK      (O)  lambda (SVK), kappa (the other laws) or 0     [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      DOUBLE PRECISION PRM(NSPRM), AMU, ABULK
      INTEGER IOPT(NSOPT)
      DOUBLE PRECISION ZERO, ONE, TWO, THREE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0, THREE = 3.0D0)
      DOUBLE PRECISION YOUNG, PNU
C
      YOUNG = PRM(IPYNG)
      PNU = PRM(IPNU)
      AMU = YOUNG/(TWO*(ONE + PNU))
      IF (IOPT(IOFRM) .EQ. IFINC) THEN
         ABULK = ZERO
      ELSE IF (IOPT(IOMAT) .EQ. IMSVK) THEN
         ABULK = YOUNG*PNU/((ONE + PNU)*(ONE - TWO*PNU))
      ELSE
         ABULK = YOUNG/(THREE*(ONE - TWO*PNU))
      END IF
      RETURN
      END
