      SUBROUTINE FLGALK(W, RHO, AMU, DT, ICONV, IVISC, RINV, SN, DNX,
     &                  VG, AC, GV, PG, FG, VOG, SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: add the Galerkin residual and its exact tangent at one
C     Gauss point to the element arrays of the 4-node fluid quad:
C     the momentum rows (FLGMOM, which gives their formula) and
C       R_a,p = int N_a div v,   div v = v_x,x + v_y,y + v_y/r,
C     with the pressure columns of the momentum rows (pressure
C     interpolated bilinearly, as the velocity).
C     a = c v - w is the convective velocity relative to the mesh
C     (a = c v on a fixed mesh). Planar: RINV = 0 (no hoop terms).
C
C     W          (I)  integration weight (w det J, times r if axi)
C                                                           [m^2 or m^3]
C     RHO        (I)  density                                   [kg/m^3]
C     AMU        (I)  dynamic viscosity                           [Pa s]
C     DT         (I)  time step, 0 = steady                          [s]
C     ICONV      (I)  c: 0 Stokes, 1 Navier-Stokes                   [-]
C     IVISC      (I)  0 Laplacian form, 1 stress form                [-]
C     RINV       (I)  1/r (axisymmetric) or 0 (planar)             [1/m]
C     SN(4)      (I)  shape functions                                [-]
C     DNX(2,4)   (I)  dN/dx, dN/dy                                 [1/m]
C     VG(2)      (I)  velocity                                     [m/s]
C     AC(2)      (I)  convective velocity c v - w                  [m/s]
C     GV(2,2)    (I)  velocity gradient dv_i/dx_j                  [1/s]
C     PG         (I)  pressure                                      [Pa]
C     FG(2)      (I)  body force                                 [N/m^3]
C     VOG(2)     (I)  velocity at the start of the step            [m/s]
C     SKE(12,12) (IO) element tangent, contributions added           [*]
C     RE(12)     (IO) element residual, contributions added          [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER ICONV, IVISC
      DOUBLE PRECISION W, RHO, AMU, DT, RINV, SN(4), DNX(2,4), VG(2)
      DOUBLE PRECISION AC(2)
      DOUBLE PRECISION GV(2,2), PG, FG(2), VOG(2), SKE(12,12), RE(12)
C     Nodes, unknowns per node (vx, vy, p) and element unknowns.
      INTEGER NEN, NDF, NEQ
      PARAMETER (NEN = 4, NDF = 3, NEQ = 12)
      DOUBLE PRECISION DIVV, DNA(2), DNB(2)
      INTEGER I, IA, IB, JA, JB
C
      CALL FLGMOM(NEN, NDF, NEQ, W, RHO, AMU, DT, ICONV, IVISC, RINV,
     &            SN, DNX, VG, AC, GV, PG, FG, VOG, SKE, RE)
      DIVV = GV(1,1) + GV(2,2) + VG(2)*RINV
      DO IA = 1, 4
         JA = 3*(IA - 1)
C        Pressure test direction: grad N_a plus the hoop part.
         DNA(1) = DNX(1,IA)
         DNA(2) = DNX(2,IA) + SN(IA)*RINV
         RE(JA+3) = RE(JA+3) + W*SN(IA)*DIVV
         DO IB = 1, 4
            JB = 3*(IB - 1)
            DNB(1) = DNX(1,IB)
            DNB(2) = DNX(2,IB) + SN(IB)*RINV
            DO I = 1, 2
               SKE(JA+I,JB+3) = SKE(JA+I,JB+3) - W*DNA(I)*SN(IB)
               SKE(JA+3,JB+I) = SKE(JA+3,JB+I) + W*SN(IA)*DNB(I)
            END DO
         END DO
      END DO
      RETURN
      END
