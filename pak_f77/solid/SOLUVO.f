      SUBROUTINE SOLUVO(IMAT, ABULK, TH, U1, U2)
C-----------------------------------------------------------------------
C     Purpose: first and second derivatives of the volumetric energy
C     U(theta): lambda/2 theta^2 for St. Venant-Kirchhoff (theta =
C     tr E), kappa/2 (theta - 1)^2 for neo-Hookean (theta = J).
C
C     IMAT       (I)  1 SVK, 2 neo-Hookean, 3 neo-Hookean+KV         [-]
C     ABULK      (I)  lambda (SVK) or kappa (neo-Hookean)           [Pa]
C     TH         (I)  theta                                          [-]
C     U1         (O)  U'(theta)                                     [Pa]
C     U2         (O)  U''(theta)                                    [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER IMAT
      DOUBLE PRECISION ABULK, TH, U1, U2
      DOUBLE PRECISION ONE
      PARAMETER (ONE = 1.0D0)
      INTEGER IMSVK
      PARAMETER (IMSVK = 1)
C
      IF (IMAT .EQ. IMSVK) THEN
         U1 = ABULK*TH
      ELSE
         U1 = ABULK*(TH - ONE)
      END IF
      U2 = ABULK
      RETURN
      END
