      SUBROUTINE FLAXWT(IAXI, RG, W, RINV, IERR)
C-----------------------------------------------------------------------
C     Purpose: geometry factors of a fluid element's Gauss point: in
C     axisymmetry the integration weight is multiplied by the radius r
C     and the hoop terms use 1/r; planar: weight unchanged, 1/r = 0.
C
C     IAXI       (I)  0 planar, 1 axisymmetric                       [-]
C     RG         (I)  second coordinate of the point (r if axi)      [m]
C     W          (IO) weight w det J in, times r if axisymmetric
C                                                           [m^2; m^3]
C     RINV       (O)  1/r (axisymmetric) or 0 (planar)             [1/m]
C     IERR       (O)  0 ok, 4 axisymmetric with r <= 0               [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER IAXI, IERR
      DOUBLE PRECISION RG, W, RINV
      DOUBLE PRECISION ZERO, ONE
      PARAMETER (ZERO = 0.0D0, ONE = 1.0D0)
C     Geometry option value of the axisymmetric case.
      INTEGER IAXSYM
      PARAMETER (IAXSYM = 1)
C
      IERR = 0
      RINV = ZERO
      IF (IAXI .EQ. IAXSYM) THEN
         IF (RG .LE. ZERO) THEN
            IERR = 4
            RETURN
         END IF
         W = W*RG
         RINV = ONE/RG
      END IF
      RETURN
      END
