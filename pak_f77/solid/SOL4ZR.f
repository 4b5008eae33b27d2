      SUBROUTINE SOL4ZR(FINT, SKU, SKV, SM, FB, GVOL, CVOL)
C-----------------------------------------------------------------------
C     Purpose: set every output array of SOL4Q to zero.
C
C     FINT(8)    (O)  internal forces                      [N/m; N/rad]
C     SKU(8,8)   (O)  dFINT/dUE                                      [*]
C     SKV(8,8)   (O)  dFINT/dVE                                      [*]
C     SM(8,8)    (O)  mass matrix                        [kg/m; kg/rad]
C     FB(8)      (O)  body-force load                      [N/m; N/rad]
C     GVOL(8)    (O)  constraint row                       [m; m^2/rad]
C     CVOL       (O)  constraint value                   [m^2; m^3/rad]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION FINT(8), SKU(8,8), SKV(8,8), SM(8,8), FB(8)
      DOUBLE PRECISION GVOL(8), CVOL
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER M, N
C
      DO N = 1, 8
         FINT(N) = ZERO
         FB(N) = ZERO
         GVOL(N) = ZERO
         DO M = 1, 8
            SKU(M,N) = ZERO
            SKV(M,N) = ZERO
            SM(M,N) = ZERO
         END DO
      END DO
      CVOL = ZERO
      RETURN
      END
