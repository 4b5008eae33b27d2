      SUBROUTINE FLU9PB(XE, SN, XG, PSI)
C-----------------------------------------------------------------------
C     Purpose: position of a point of a 9-node quad and the P1disc
C     pressure basis of FLU9Q there, PSI = (1, x - xc, y - yc) with
C     (xc, yc) = node 9, so that p = PSI . PE.
C
C     XE(2,9)    (I)  node coordinates, SHP9Q order                  [m]
C     SN(9)      (I)  shape functions at the point                   [-]
C     XG(2)      (O)  position of the point                          [m]
C     PSI(3)     (O)  pressure basis (1, x - xc, y - yc)       [-, m, m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), SN(9), XG(2), PSI(3)
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
C     Node whose position is the origin of the pressure basis.
      INTEGER ICENT
      PARAMETER (ICENT = 9)
      INTEGER I, IA
C
      DO I = 1, 2
         XG(I) = ZERO
      END DO
      DO IA = 1, 9
         DO I = 1, 2
            XG(I) = XG(I) + SN(IA)*XE(I,IA)
         END DO
      END DO
      PSI(1) = ONE
      PSI(2) = XG(1) - XE(1,ICENT)
      PSI(3) = XG(2) - XE(2,ICENT)
      RETURN
      END
