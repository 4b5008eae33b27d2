      SUBROUTINE SUPGSG(XE, SIGMA, S, G, AN, DG, DN, DS)
C-----------------------------------------------------------------------
C     Purpose: gap, normal and projection parameter of a node P that
C     projects inside a segment (0 <= s <= 1), with their derivatives
C     with respect to the coordinates (xp, yp, xa, ya, xb, yb).
C     t = xb - xa, L = |t|, th = t/L, n = SIGMA (th_y, -th_x),
C     g = (xp - xa).n, s = (xp - xa).t/L^2. Exact differentials:
C       dg = n.dxp - (1 - s) n.dxa - s n.dxb
C       dn = -th (n.dt)/L
C       ds = [th.dxp - (1-s) th.dxa - s th.dxb + (g/L) n.dt]/L.
C
C     XE(2,3)   (I) coordinates of P, A, B (|t| > 0 checked by the
C                   caller)                                         [m]
C     SIGMA     (I) +1 or -1: side of the normal                   [-]
C     S         (O) projection parameter in [0, 1]                 [-]
C     G         (O) gap (xp - xa).n                                [m]
C     AN(2)     (O) unit normal n                                  [-]
C     DG(6)     (O) dg/dXE                                         [-]
C     DN(2,6)   (O) dn/dXE                                       [1/m]
C     DS(6)     (O) ds/dXE                                       [1/m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,3), SIGMA, S, G, AN(2), DG(6), DN(2,6)
      DOUBLE PRECISION DS(6)
      DOUBLE PRECISION ONE
      PARAMETER (ONE = 1.0D0)
      DOUBLE PRECISION T(2), TH(2), W(2), AL
      INTEGER I, J
C
      T(1) = XE(1,3) - XE(1,2)
      T(2) = XE(2,3) - XE(2,2)
      AL = SQRT(T(1)**2 + T(2)**2)
      TH(1) = T(1)/AL
      TH(2) = T(2)/AL
      AN(1) = SIGMA*TH(2)
      AN(2) = -SIGMA*TH(1)
      W(1) = XE(1,1) - XE(1,2)
      W(2) = XE(2,1) - XE(2,2)
      S = (W(1)*TH(1) + W(2)*TH(2))/AL
      G = W(1)*AN(1) + W(2)*AN(2)
      DO J = 1, 2
         DG(J) = AN(J)
         DG(2+J) = -(ONE - S)*AN(J)
         DG(4+J) = -S*AN(J)
         DS(J) = TH(J)/AL
         DS(2+J) = (-(ONE - S)*TH(J) - G*AN(J)/AL)/AL
         DS(4+J) = (-S*TH(J) + G*AN(J)/AL)/AL
         DO I = 1, 2
            DN(I,J) = 0.0D0
            DN(I,2+J) = TH(I)*AN(J)/AL
            DN(I,4+J) = -TH(I)*AN(J)/AL
         END DO
      END DO
      RETURN
      END
