      SUBROUTINE FLINTP(NEN, LDU, UE, VOLD, WE, BF, SN, DNX, VG, GV,
     &                  FG, VOG, WG)
C-----------------------------------------------------------------------
C     Purpose: interpolate the nodal velocity fields of a fluid quad
C     with NEN velocity nodes (FLU4Q: 4, FLU9Q: 9) to one point:
C     velocity and its gradient, body force, velocity at the start of
C     the step and mesh velocity.
C
C     NEN        (I)  number of velocity nodes                       [-]
C     LDU        (I)  leading dimension of UE (FLU4Q 3: vx, vy, p;
C                     FLU9Q 2: vx, vy)                               [-]
C     UE(LDU,NEN)(I)  nodal state, rows 1, 2 = vx, vy              [m/s]
C     VOLD(2,NEN)(I)  nodal velocity at the start of the step      [m/s]
C     WE(2,NEN)  (I)  nodal mesh velocity                          [m/s]
C     BF(2,NEN)  (I)  nodal body force per unit volume           [N/m^3]
C     SN(NEN)    (I)  shape functions at the point                   [-]
C     DNX(2,NEN) (I)  physical shape-function derivatives          [1/m]
C     VG(2)      (O)  velocity                                     [m/s]
C     GV(2,2)    (O)  velocity gradient, GV(i,j) = dv_i/dx_j       [1/s]
C     FG(2)      (O)  body force                                 [N/m^3]
C     VOG(2)     (O)  velocity at the start of the step            [m/s]
C     WG(2)      (O)  mesh velocity                                [m/s]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER NEN, LDU
      DOUBLE PRECISION UE(LDU,NEN), VOLD(2,NEN), WE(2,NEN), BF(2,NEN)
      DOUBLE PRECISION SN(NEN), DNX(2,NEN)
      DOUBLE PRECISION VG(2), GV(2,2), FG(2), VOG(2), WG(2)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, J, IA
C
      DO I = 1, 2
         VG(I) = ZERO
         FG(I) = ZERO
         VOG(I) = ZERO
         WG(I) = ZERO
         DO J = 1, 2
            GV(I,J) = ZERO
         END DO
      END DO
      DO IA = 1, NEN
         DO I = 1, 2
            VG(I) = VG(I) + SN(IA)*UE(I,IA)
            FG(I) = FG(I) + SN(IA)*BF(I,IA)
            VOG(I) = VOG(I) + SN(IA)*VOLD(I,IA)
            WG(I) = WG(I) + SN(IA)*WE(I,IA)
            DO J = 1, 2
               GV(I,J) = GV(I,J) + DNX(J,IA)*UE(I,IA)
            END DO
         END DO
      END DO
      RETURN
      END
