      SUBROUTINE FLHDIA(XE, H)
C-----------------------------------------------------------------------
C     Purpose: element size of a 4-node quadrilateral taken as its
C     longest diagonal (element-size option 1 of FLU4Q).
C
C     XE(2,4)    (I)  node coordinates, counter-clockwise            [m]
C     H          (O)  max(|x3 - x1|, |x4 - x2|)                      [m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,4), H
      DOUBLE PRECISION D13, D24
C
      D13 = SQRT((XE(1,3) - XE(1,1))**2 + (XE(2,3) - XE(2,1))**2)
      D24 = SQRT((XE(1,4) - XE(1,2))**2 + (XE(2,4) - XE(2,2))**2)
      H = MAX(D13, D24)
      RETURN
      END
