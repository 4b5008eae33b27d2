      DOUBLE PRECISION FUNCTION SOLEXS(ALPHA, AL, N)
C-----------------------------------------------------------------------
C     Purpose: tr b_iso - 3 of an isochoric left Cauchy-Green tensor
C     given by the logarithms AL of its principal values (sum 0) with
C     the logarithms scaled by ALPHA: sum_i exp(ALPHA AL(i)) - N
C     (SOLBER).
C
C     ALPHA      (I)  factor on the logarithms                       [-]
C     AL(3)      (I)  logarithms of the principal values, 1..N used  [-]
C     N          (I)  principal values counted: 3 axisymmetric, 2
C                     plane strain                                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION ALPHA, AL(3)
      INTEGER N
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION S
      INTEGER I
C
      S = ZERO
      DO I = 1, N
         S = S + EXP(ALPHA*AL(I))
      END DO
      SOLEXS = S - DBLE(N)
      RETURN
      END
