      SUBROUTINE SOLUVO(IMAT, ABULK, TH, U1, U2)
C-----------------------------------------------------------------------
C     Purpose: first and second derivatives of the volumetric energy
C     U(theta): lambda/2 theta^2 for St. Venant-Kirchhoff (theta =
C     tr E), kappa/2 (theta - 1)^2 for the other laws (theta = J).
C
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     ABULK      (I)  lambda (SVK) or kappa (the other laws)       [Pa]
C     TH         (I)  theta                                          [-]
C     U1         (O)  U'(theta)                                     [Pa]
C     U2         (O)  U''(theta)                                    [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IMAT
      DOUBLE PRECISION ABULK, TH, U1, U2
      DOUBLE PRECISION ONE
      PARAMETER (ONE = 1.0D0)
C
      IF (IMAT .EQ. IMSVK) THEN
         U1 = ABULK*TH
      ELSE
         U1 = ABULK*(TH - ONE)
      END IF
      U2 = ABULK
      RETURN
      END
