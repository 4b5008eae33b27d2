      SUBROUTINE SUPGEN(XE, IEND, SIGMA, G, AN, DG, DN)
C-----------------------------------------------------------------------
C     Purpose: gap and normal of a node P whose projection falls beyond
C     an end E of a segment, with their derivatives with respect to the
C     coordinates (xp, yp, xa, ya, xb, yb).
C     w = xp - xE, r = |w| > 0, n = SIGMA w/r, g = SIGMA r:
C       dg = n.(dxp - dxE),  dn = SIGMA (I - n n^T)(dxp - dxE)/r.
C
C     XE(2,3)   (I) coordinates of P, A, B                          [m]
C     IEND      (I) the end: 2 = A (s < 0), 3 = B (s > 1)          [-]
C     SIGMA     (I) +1 or -1: sign of the gap                      [-]
C     G         (O) gap                                            [m]
C     AN(2)     (O) unit normal n                                  [-]
C     DG(6)     (O) dg/dXE                                         [-]
C     DN(2,6)   (O) dn/dXE                                       [1/m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,3), SIGMA, G, AN(2), DG(6), DN(2,6)
      INTEGER IEND
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
      DOUBLE PRECISION W(2), R, DIJ
      INTEGER I, J, Q
C
      W(1) = XE(1,1) - XE(1,IEND)
      W(2) = XE(2,1) - XE(2,IEND)
      R = SQRT(W(1)**2 + W(2)**2)
      AN(1) = SIGMA*W(1)/R
      AN(2) = SIGMA*W(2)/R
      G = SIGMA*R
      DO Q = 1, 6
         DG(Q) = ZERO
         DN(1,Q) = ZERO
         DN(2,Q) = ZERO
      END DO
      DO J = 1, 2
         DG(J) = AN(J)
         DG(2*(IEND-1)+J) = -AN(J)
         DO I = 1, 2
            DIJ = ZERO
            IF (I .EQ. J) DIJ = ONE
            DN(I,J) = SIGMA*(DIJ - AN(I)*AN(J))/R
            DN(I,2*(IEND-1)+J) = -DN(I,J)
         END DO
      END DO
      RETURN
      END
