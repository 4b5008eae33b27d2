      SUBROUTINE FLGPST(XE, UE, VOLD, WE, BF, SN, DNX, VG, GV, PG, GP,
     &                  FG, VOG, WG, RG)
C-----------------------------------------------------------------------
C     Purpose: interpolate the fluid state of a 4-node quadrilateral to
C     one Gauss point (the velocity fields by FLINTP; pressure, its
C     gradient and the radius here).
C
C     XE(2,4)    (I)  node coordinates                               [m]
C     UE(3,4)    (I)  nodal vx, vy, p                          [m/s, Pa]
C     VOLD(2,4)  (I)  nodal velocity at the start of the step      [m/s]
C     WE(2,4)    (I)  nodal mesh velocity                          [m/s]
C     BF(2,4)    (I)  nodal body force per unit volume           [N/m^3]
C     SN(4)      (I)  shape functions at the point                   [-]
C     DNX(2,4)   (I)  physical shape-function derivatives          [1/m]
C     VG(2)      (O)  velocity                                     [m/s]
C     GV(2,2)    (O)  velocity gradient, GV(i,j) = dv_i/dx_j       [1/s]
C     PG         (O)  pressure                                      [Pa]
C     GP(2)      (O)  pressure gradient                           [Pa/m]
C     FG(2)      (O)  body force                                 [N/m^3]
C     VOG(2)     (O)  velocity at the start of the step            [m/s]
C     WG(2)      (O)  mesh velocity                                [m/s]
C     RG        (O) second coordinate y (the radius r when
C                   axisymmetric)                                  [m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,4), UE(3,4), VOLD(2,4), WE(2,4), BF(2,4)
      DOUBLE PRECISION SN(4)
      DOUBLE PRECISION DNX(2,4), VG(2), GV(2,2), PG, GP(2), FG(2)
      DOUBLE PRECISION VOG(2), WG(2), RG
C     Velocity nodes, and unknowns per node in UE (vx, vy, p).
      INTEGER NEN, LDU
      PARAMETER (NEN = 4, LDU = 3)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      INTEGER I, IA
C
      CALL FLINTP(NEN, LDU, UE, VOLD, WE, BF, SN, DNX, VG, GV, FG, VOG,
     &            WG)
      PG = ZERO
      RG = ZERO
      DO I = 1, 2
         GP(I) = ZERO
      END DO
      DO IA = 1, 4
         PG = PG + SN(IA)*UE(3,IA)
         RG = RG + SN(IA)*XE(2,IA)
         DO I = 1, 2
            GP(I) = GP(I) + DNX(I,IA)*UE(3,IA)
         END DO
      END DO
      RETURN
      END
