      SUBROUTINE GAUSS1(NG, XG, WG, IERR)
C-----------------------------------------------------------------------
C     Purpose: points and weights of the Gauss-Legendre rule with NG
C     points on [-1,1] (exact for polynomials of degree 2*NG-1).
C
C     NG         (I)  number of points, 1..3                         [-]
C     XG(3)      (O)  abscissae, entries 1..NG used                  [-]
C     WG(3)      (O)  weights (sum 2), entries 1..NG used            [-]
C     IERR       (O)  0 ok, 2 NG outside 1..3                        [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER NG, IERR
      DOUBLE PRECISION XG(3), WG(3)
      DOUBLE PRECISION ZERO, ONE, TWO, THREE, FIVE, EIGHT, NINE, SIX
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0, TWO = 2.0D0, THREE = 3.0D0)
      PARAMETER (FIVE = 5.0D0, SIX = 6.0D0, EIGHT = 8.0D0, NINE = 9.0D0)
      INTEGER I
C
      IERR = 0
      DO I = 1, 3
         XG(I) = ZERO
         WG(I) = ZERO
      END DO
      IF (NG .EQ. 1) THEN
         WG(1) = TWO
      ELSE IF (NG .EQ. 2) THEN
         XG(1) = -ONE/SQRT(THREE)
         XG(2) = ONE/SQRT(THREE)
         WG(1) = ONE
         WG(2) = ONE
      ELSE IF (NG .EQ. 3) THEN
         XG(1) = -SQRT(SIX/(TWO*FIVE))
         XG(3) = SQRT(SIX/(TWO*FIVE))
         WG(1) = FIVE/NINE
         WG(2) = EIGHT/NINE
         WG(3) = FIVE/NINE
      ELSE
         IERR = 2
      END IF
      RETURN
      END
