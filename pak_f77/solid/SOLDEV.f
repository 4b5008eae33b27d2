      SUBROUTINE SOLDEV(IMAT, AMU, F, DETF, FINV, P, A)
C-----------------------------------------------------------------------
C     Purpose: first Piola-Kirchhoff stress and its derivative dP/dF of
C     the shear (non-volumetric) part of the elastic energy of the
C     material: mu E:E for St. Venant-Kirchhoff (SOLSVD), the
C     isochoric neo-Hookean mu/2 (J^(-2/3) I1 - 3) otherwise (SOLNHD).
C
C     IMAT       (I)  1 SVK, 2 neo-Hookean, 3 neo-Hookean+Kelvin-Voigt
C     AMU        (I)  shear modulus                                 [Pa]
C     F(3,3)     (I)  deformation gradient                           [-]
C     DETF       (I)  det F (> 0)                                    [-]
C     FINV(3,3)  (I)  F^-1                                           [-]
C     P(3,3)     (O)  first Piola-Kirchhoff stress P(i,J)           [Pa]
C     A(3,3,3,3) (O)  A(i,J,k,L) = dP(i,J)/dF(k,L)                  [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER IMAT
      DOUBLE PRECISION AMU, F(3,3), DETF, FINV(3,3), P(3,3)
      DOUBLE PRECISION A(3,3,3,3)
      INTEGER IMSVK
      PARAMETER (IMSVK = 1)
C
      IF (IMAT .EQ. IMSVK) THEN
         CALL SOLSVD(AMU, F, P, A)
      ELSE
         CALL SOLNHD(AMU, F, DETF, FINV, P, A)
      END IF
      RETURN
      END
