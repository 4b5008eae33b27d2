      SUBROUTINE SOLBER(B, TARGET, IAXI, BNEW)
C-----------------------------------------------------------------------
C     Purpose: a left Cauchy-Green tensor with its isochoric strain
C     tr b_iso - 3 (SOLISE) raised to a target: b with the logarithms
C     of the principal values of its isochoric part scaled by a factor
C     alpha >= 1, the volumetric part and the principal directions
C     kept. The mean of several det-1 tensors (an element mean of
C     transferred b) has det >= 1, and scaling it back to det 1
C     shrinks its trace: this puts the mean of the samples' isochoric
C     neo-Hookean energies (SOLNHD) back. alpha = 1 (BNEW = B) when B
C     already holds the target or its isochoric part is the identity;
C     alpha is at most AMXLOG (a mean whose samples nearly cancel keeps
C     what that gives). alpha by Newton's method (the strain is convex
C     and increasing in alpha > 0).
C
C     B(3,3)     (I)  b: symmetric in-plane block, b33 the hoop
C                     component (axisymmetric) or 1 (plane strain),
C                     couplings zero                                 [-]
C     TARGET     (I)  the wanted tr b_iso - 3 (>= 0)                 [-]
C     IAXI       (I)  0 plane strain (in-plane block only), 1
C                     axisymmetric (all three components)            [-]
C     BNEW(3,3)  (O)  the scaled b                                   [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION B(3,3), TARGET, BNEW(3,3)
      INTEGER IAXI
      DOUBLE PRECISION SOLEXS
      EXTERNAL SOLEXS
      DOUBLE PRECISION ZERO, HALF, ONE, TWO
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, ONE = 1.0D0, TWO = 2.0D0)
C     Largest factor on the logarithms [-]; tolerances of the identity
C     test and of Newton's method (relative to 1 + TARGET) [-].
      DOUBLE PRECISION AMXLOG, TOLID, TOLNEW
      PARAMETER (AMXLOG = 2.0D0, TOLID = 1.0D-12, TOLNEW = 1.0D-14)
      INTEGER IAXSYM, MAXIT
      PARAMETER (IAXSYM = 1, MAXIT = 60)
      DOUBLE PRECISION AMID, RAD, THETA, Q(2,2), ALAM(3), C, AL(3)
      DOUBLE PRECISION F, DF, ALPHA, ALMAX, PROD
      INTEGER N, I, J, IT
C
      DO J = 1, 3
         DO I = 1, 3
            BNEW(I,J) = B(I,J)
         END DO
      END DO
      ALPHA = ONE
C     Principal values and directions of the in-plane block.
      AMID = HALF*(B(1,1) + B(2,2))
      RAD = SQRT((HALF*(B(1,1) - B(2,2)))**2 + B(1,2)**2)
      THETA = HALF*ATAN2(TWO*B(1,2), B(1,1) - B(2,2))
      Q(1,1) = COS(THETA)
      Q(2,1) = SIN(THETA)
      Q(1,2) = -SIN(THETA)
      Q(2,2) = COS(THETA)
      ALAM(1) = AMID + RAD
      ALAM(2) = AMID - RAD
      ALAM(3) = B(3,3)
C     Logarithms of the principal values of the isochoric part.
      N = 2
      IF (IAXI .EQ. IAXSYM) N = 3
      PROD = ONE
      DO I = 1, N
         PROD = PROD*ALAM(I)
      END DO
      C = PROD**(-ONE/DBLE(N))
      DO I = 1, 3
         AL(I) = ZERO
      END DO
      DO I = 1, N
         AL(I) = LOG(C*ALAM(I))
      END DO
      ALMAX = ZERO
      DO I = 1, N
         ALMAX = MAX(ALMAX, ABS(AL(I)))
      END DO
      IF (ALMAX .LT. TOLID .OR. SOLEXS(ONE, AL, N) .GE. TARGET) RETURN
      DO IT = 1, MAXIT
         F = SOLEXS(ALPHA, AL, N) - TARGET
         DF = ZERO
         DO I = 1, N
            DF = DF + AL(I)*EXP(ALPHA*AL(I))
         END DO
         IF (ABS(F) .LE. TOLNEW*(ONE + TARGET) .OR. DF .LE. ZERO)
     &      GOTO 100
         ALPHA = MIN(AMXLOG, MAX(ONE, ALPHA - F/DF))
         IF (ALPHA .EQ. AMXLOG .AND. SOLEXS(ALPHA, AL, N) .LE. TARGET)
     &      GOTO 100
      END DO
  100 CONTINUE
      DO I = 1, N
         ALAM(I) = EXP(ALPHA*AL(I))/C
      END DO
C     b_new = Q diag(lambda1, lambda2) Q^T, made exactly symmetric.
      DO J = 1, 2
         DO I = 1, 2
            BNEW(I,J) = Q(I,1)*(ALAM(1)*Q(J,1))
     &                + Q(I,2)*(ALAM(2)*Q(J,2))
         END DO
      END DO
      BNEW(1,2) = HALF*(BNEW(1,2) + BNEW(2,1))
      BNEW(2,1) = BNEW(1,2)
      BNEW(3,3) = ALAM(3)
      RETURN
      END
