      SUBROUTINE SOLGPS(IMAT, IFORM, AMU, ABULK, ETA, CLAW, F, FDOT,
     &                  THBAR, PE, P, A, AVV, THF, DETF, IERR)
C-----------------------------------------------------------------------
C     Purpose: total first Piola-Kirchhoff stress of the solid at one
C     point (shear part + volumetric part + Kelvin-Voigt viscous part)
C     and its exact derivatives with respect to F and to dF/dt.
C     P = P_dev(F) + Q dtheta/dF + P_v(F, Fdot), Q from SOLVOL.
C
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     IFORM      (I)  0 displacement, 1 mean dilatation,
C                     2 incompressible                               [-]
C     AMU        (I)  shear modulus                                 [Pa]
C     ABULK      (I)  lambda (SVK) or kappa (neo-Hookean); unused
C                     for IFORM = 2                                 [Pa]
C     ETA        (I)  viscosity (used for IMAT = IMNHKV only)     [Pa s]
C     CLAW(NPLAW) (I) the law's constants beyond E and nu (SOLDEV)  [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     FDOT(3,3)  (I)  its rate (used for IMAT = IMNHKV only)       [1/s]
C     THBAR      (I)  element average of theta (IFORM = 1 only)      [-]
C     PE         (I)  element pressure multiplier (IFORM = 2 only)  [Pa]
C     P(3,3)     (O)  first Piola-Kirchhoff stress                  [Pa]
C     A(3,3,3,3) (O)  dP/dF (the element term of IFORM = 1 apart)   [Pa]
C     AVV(3,3,3,3) (O) dP/dFdot (zero unless IMAT = IMNHKV)       [Pa s]
C     THF(3,3)   (O)  dtheta/dF (= dJ/dF when IFORM = 2)             [-]
C     DETF       (O)  J = det F                                      [-]
C     IERR       (O)  0 ok; 1 det F <= 0 (outputs then undefined)    [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IMAT, IFORM, IERR
      DOUBLE PRECISION AMU, ABULK, ETA, CLAW(NPLAW), F(3,3), FDOT(3,3)
      DOUBLE PRECISION THBAR, PE
      DOUBLE PRECISION P(3,3), A(3,3,3,3), AVV(3,3,3,3), THF(3,3)
      DOUBLE PRECISION DETF
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION FINV(3,3), TH, THFF(3,3,3,3), Q, QQ
      DOUBLE PRECISION PV(3,3), AVF(3,3,3,3)
      INTEGER I, J, K, L
C
      CALL SOLJ3(F, DETF, FINV, IERR)
      IF (IERR .NE. 0) RETURN
      CALL SOLDEV(IMAT, AMU, CLAW, F, DETF, FINV, P, A)
      CALL SOLVTH(IMAT, IFORM, F, DETF, FINV, TH, THF, THFF)
      CALL SOLVOL(IMAT, IFORM, ABULK, TH, THBAR, PE, Q, QQ)
      CALL SOLADV(Q, QQ, THF, THFF, P, A)
      IF (IMAT .EQ. IMNHKV) THEN
         CALL SOLKV(ETA, F, FDOT, DETF, FINV, PV, AVF, AVV)
         DO L = 1, 3
            DO K = 1, 3
               P(K,L) = P(K,L) + PV(K,L)
               DO J = 1, 3
                  DO I = 1, 3
                     A(I,J,K,L) = A(I,J,K,L) + AVF(I,J,K,L)
                  END DO
               END DO
            END DO
         END DO
      ELSE
         DO L = 1, 3
            DO K = 1, 3
               DO J = 1, 3
                  DO I = 1, 3
                     AVV(I,J,K,L) = ZERO
                  END DO
               END DO
            END DO
         END DO
      END IF
      RETURN
      END
