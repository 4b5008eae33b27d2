      SUBROUTINE FLHARE(XE, H, IERR)
C-----------------------------------------------------------------------
C     Purpose: element size of a 4-node quadrilateral taken as the
C     diameter of the circle of equal area, h = sqrt(4 A / pi)
C     (element-size option 2 of FLU4Q; fall-back of option 3).
C
C     XE(2,4)    (I)  node coordinates, counter-clockwise            [m]
C     H          (O)  sqrt(4 A / pi), A the (planar) element area    [m]
C     IERR      (O) 0 ok, 1 area <= 0 (clockwise or degenerate);
C                   H is then zero                                 [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,4), H
      INTEGER IERR
      DOUBLE PRECISION HALF, FOUR, ZERO, PI
      PARAMETER (HALF = 0.5D0, FOUR = 4.0D0, ZERO = 0.0D0)
      PARAMETER (PI = 3.14159265358979323846D0)
      DOUBLE PRECISION AREA
C
      IERR = 0
C     Area of a quadrilateral: half the cross product of its diagonals.
      AREA = HALF*((XE(1,3) - XE(1,1))*(XE(2,4) - XE(2,2))
     &           - (XE(2,3) - XE(2,1))*(XE(1,4) - XE(1,2)))
      IF (AREA .LE. ZERO) THEN
         IERR = 1
         H = ZERO
         RETURN
      END IF
      H = SQRT(FOUR*AREA/PI)
      RETURN
      END
