      SUBROUTINE SOLDEV(IMAT, AMU, CLAW, F, DETF, FINV, P, A)
C-----------------------------------------------------------------------
C     Purpose: first Piola-Kirchhoff stress and its derivative dP/dF of
C     the shear (non-volumetric) part of the elastic energy of the
C     material law: mu E:E for St. Venant-Kirchhoff (SOLSVD), the
C     isochoric Mooney-Rivlin C10 (I1bar - 3) + C01 (I2bar - 3) with
C     C10 = mu/2 - C01 (SOLMRD), the isochoric neo-Hookean
C     mu/2 (J^(-2/3) I1 - 3) otherwise (SOLNHD). This is the one place
C     a new law's shear energy is chosen.
C
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     AMU        (I)  shear modulus                                 [Pa]
C     CLAW(NPLAW) (I) the law's constants PRM(IPLAW..) (SOLPAR.inc):
C                     Mooney-Rivlin CLAW(1) = C01; unused otherwise [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (I)  det F (> 0)                                    [-]
C     FINV(3,3)  (I)  F^-1                                           [-]
C     P(3,3)     (O)  first Piola-Kirchhoff stress P(i,J)           [Pa]
C     A(3,3,3,3) (O)  A(i,J,k,L) = dP(i,J)/dF(k,L)                  [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IMAT
      DOUBLE PRECISION AMU, CLAW(NPLAW), F(3,3), DETF, FINV(3,3)
      DOUBLE PRECISION P(3,3), A(3,3,3,3)
      DOUBLE PRECISION HALF
      PARAMETER (HALF = 0.5D0)
C
      IF (IMAT .EQ. IMSVK) THEN
         CALL SOLSVD(AMU, F, P, A)
      ELSE IF (IMAT .EQ. IMMR) THEN
         CALL SOLMRD(HALF*AMU - CLAW(1), CLAW(1), F, DETF, FINV, P, A)
      ELSE
         CALL SOLNHD(AMU, F, DETF, FINV, P, A)
      END IF
      RETURN
      END
