      SUBROUTINE SOLISE(B, IAXI, STRAIN)
C-----------------------------------------------------------------------
C     Purpose: the isochoric strain measure tr b_iso - 3 of a left
C     Cauchy-Green tensor, b_iso = c b scaled as SOLISF scales it
C     (axisymmetric: all of b; plane strain: its in-plane block, the
C     out-of-plane b33 as it is). It is 2 W / mu of the isochoric
C     neo-Hookean energy (SOLNHD), >= 0, zero for a pure volume change.
C
C     B(3,3)     (I)  b, couplings of the third component zero       [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric                 [-]
C     STRAIN     (O)  tr b_iso - 3                                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION B(3,3), STRAIN
      INTEGER IAXI
      DOUBLE PRECISION THREE
      PARAMETER (THREE = 3.0D0)
      INTEGER IAXSYM
      PARAMETER (IAXSYM = 1)
      DOUBLE PRECISION C
C
      CALL SOLISF(B, SQRT(B(1,1)*B(2,2) - B(1,2)*B(2,1)), IAXI, C)
      IF (IAXI .EQ. IAXSYM) THEN
         STRAIN = C*(B(1,1) + B(2,2) + B(3,3)) - THREE
      ELSE
         STRAIN = C*(B(1,1) + B(2,2)) + B(3,3) - THREE
      END IF
      RETURN
      END
