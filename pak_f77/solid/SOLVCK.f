      SUBROUTINE SOLVCK(VR, DETV, IERR)
C-----------------------------------------------------------------------
C     Purpose: check one reference stretch V0 of the solid (the left
C     stretch of the map from the stress-free state to the reference
C     configuration, see SOL4QR) and return its determinant J0.
C     Accepted: exactly symmetric (V0(1,2) = V0(2,1); the caller
C     symmetrises a computed stretch), V0(1,3) = V0(2,3) = V0(3,1) =
C     V0(3,2) = 0 (in-plane block plus the hoop or out-of-plane
C     stretch V0(3,3)), and positive definite: V0(1,1) > 0,
C     V0(1,1) V0(2,2) - V0(1,2)^2 > 0, V0(3,3) > 0.
C
C     VR(3,3)    (I)  stretch V0                                     [-]
C     DETV       (O)  J0 = det V0 (0 when IERR /= 0)                 [-]
C     IERR       (O)  0 ok; 3 not symmetric, coupling entries not
C                     zero, not positive definite or NaN             [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION VR(3,3), DETV
      INTEGER IERR
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER IERINP
      PARAMETER (IERINP = 3)
      DOUBLE PRECISION DET2
C
      IERR = 0
      DETV = ZERO
      IF (.NOT. (VR(1,2) .EQ. VR(2,1))) IERR = IERINP
      IF (.NOT. (VR(1,3) .EQ. ZERO .AND. VR(2,3) .EQ. ZERO
     &    .AND. VR(3,1) .EQ. ZERO .AND. VR(3,2) .EQ. ZERO))
     &   IERR = IERINP
      DET2 = VR(1,1)*VR(2,2) - VR(1,2)*VR(2,1)
C     Written so that NaN entries fail too.
      IF (.NOT. (VR(1,1) .GT. ZERO .AND. DET2 .GT. ZERO
     &    .AND. VR(3,3) .GT. ZERO)) IERR = IERINP
      IF (IERR .NE. 0) RETURN
      DETV = DET2*VR(3,3)
      RETURN
      END
