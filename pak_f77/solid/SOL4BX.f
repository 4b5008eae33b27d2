      SUBROUTINE SOL4BX(XE0, XE, VRE, XI, ETA, IAXI, B, RDET, IERR)
C-----------------------------------------------------------------------
C     Purpose: total left Cauchy-Green tensor b = F_r V0 V0^T F_r^T of
C     a 4-node solid quad at any reference point: F_r from the node
C     coordinates (SOLFRX), V0 interpolated from the Gauss points
C     (SOL4VX), b and sqrt det of its in-plane block (SOLCGB). Used to
C     carry the deformation of an old mesh onto a new one.
C
C     XE0(2,4)   (I)  reference node coordinates (axisymmetric: x
C                     axial, y = R radial)                           [m]
C     XE(2,4)    (I)  current node coordinates                       [m]
C     VRE(3,3,4) (I)  reference stretch V0 at the Gauss points,
C                     SOL4QR's order                                 [-]
C     XI, ETA    (I)  reference coordinates of the point             [-]
C     IAXI       (I)  0 plane strain, 1 axisymmetric (hoop term)     [-]
C     B(3,3)     (O)  b; zero when IERR /= 0                         [-]
C     RDET       (O)  sqrt(b11 b22 - b12 b21); zero when IERR /= 0   [-]
C     IERR       (O)  0 ok; 1 degenerate reference element there     [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE0(2,4), XE(2,4), VRE(3,3,4), XI, ETA
      DOUBLE PRECISION B(3,3), RDET
      INTEGER IAXI, IERR
      DOUBLE PRECISION FR(3,3), VR(3,3)
C
      CALL SOLFRX(XE0, XE, XI, ETA, IAXI, FR, IERR)
      CALL SOL4VX(VRE, XI, ETA, VR)
      CALL SOLCGB(FR, VR, B, RDET)
      RETURN
      END
