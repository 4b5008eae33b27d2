      SUBROUTINE FLU9ST(XE, VE, PE, VOLD, WE, BF, SN, DNX, VG, GV, PG,
     &                  PSI, FG, VOG, WG, RG)
C-----------------------------------------------------------------------
C     Purpose: interpolate the fluid state of a 9-node Q2/P1disc
C     quadrilateral to one point: biquadratic velocity, body force,
C     old and mesh velocity (FLINTP); linear discontinuous pressure
C     p = PE(1) + PE(2) (x - xc) + PE(3) (y - yc), (xc, yc) = node 9,
C     with its basis PSI = (1, x - xc, y - yc) (FLU9PB).
C
C     XE(2,9)    (I)  node coordinates, SHP9Q order                  [m]
C     VE(2,9)    (I)  nodal vx, vy                                 [m/s]
C     PE(3)      (I)  pressure dofs p0, dp/dx, dp/dy
C                                                    [Pa, Pa/m, Pa/m]
C     VOLD(2,9)  (I)  nodal velocity at the start of the step      [m/s]
C     WE(2,9)    (I)  nodal mesh velocity                          [m/s]
C     BF(2,9)    (I)  nodal body force per unit volume           [N/m^3]
C     SN(9)      (I)  shape functions at the point                   [-]
C     DNX(2,9)   (I)  physical shape-function derivatives          [1/m]
C     VG(2)      (O)  velocity                                     [m/s]
C     GV(2,2)    (O)  velocity gradient, GV(i,j) = dv_i/dx_j       [1/s]
C     PG         (O)  pressure                                      [Pa]
C     PSI(3)     (O)  pressure basis (1, x - xc, y - yc)       [-, m, m]
C     FG(2)      (O)  body force                                 [N/m^3]
C     VOG(2)     (O)  velocity at the start of the step            [m/s]
C     WG(2)      (O)  mesh velocity                                [m/s]
C     RG         (O)  second coordinate y (the radius r when
C                     axisymmetric)                                  [m]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION XE(2,9), VE(2,9), PE(3), VOLD(2,9), WE(2,9)
      DOUBLE PRECISION BF(2,9), SN(9), DNX(2,9)
      DOUBLE PRECISION VG(2), GV(2,2), PG, PSI(3), FG(2), VOG(2), WG(2)
      DOUBLE PRECISION RG
C     Velocity nodes, unknowns per node in VE.
      INTEGER NEN, LDU
      PARAMETER (NEN = 9, LDU = 2)
      DOUBLE PRECISION XG(2)
C
      CALL FLINTP(NEN, LDU, VE, VOLD, WE, BF, SN, DNX, VG, GV, FG, VOG,
     &            WG)
      CALL FLU9PB(XE, SN, XG, PSI)
      RG = XG(2)
      PG = PSI(1)*PE(1) + PSI(2)*PE(2) + PSI(3)*PE(3)
      RETURN
      END
