      SUBROUTINE FLGMOM(NEN, NDF, LDK, W, RHO, AMU, DT, ICONV, IVISC,
     &                  RINV, SN, DNX, VG, AC, GV, PG, FG, VOG, SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: add the Galerkin momentum residual at one Gauss point,
C     and its exact derivative with respect to the nodal velocities
C     (the velocity-velocity block), to the element arrays of a fluid
C     quad with NEN velocity nodes (FLU4Q: 4, FLU9Q: 9):
C       R_a,i = int [ N_a (rho (v-v_old)/dt + rho grad v.a - f)_i
C                     + visc(N_a, v)_i - p (dN_a/dx_i + d_i2 N_a/r) ]
C     visc(N_a, v)_i: Laplacian  mu grad N_a . grad v_i
C                                + d_i2 mu N_a v_y/r^2,
C                     stress     mu grad N_a . (grad v_i + d_i v)
C                                + d_i2 2 mu N_a v_y/r^2.
C     a = c v - w is the convective velocity relative to the mesh
C     (a = c v on a fixed mesh). Planar: RINV = 0 (no hoop terms).
C     The derivative of the pressure term is the caller's (it depends
C     on the pressure interpolation). Row of velocity component i of
C     node a: NDF*(a-1) + i.
C
C     NEN        (I)  number of velocity nodes                       [-]
C     NDF        (I)  row stride per node (FLU4Q 3: vx, vy, p;
C                     FLU9Q 2: vx, vy)                               [-]
C     LDK        (I)  leading dimension of SKE                       [-]
C     W          (I)  integration weight (w det J, times r if axi)
C                                                           [m^2 or m^3]
C     RHO        (I)  density                                   [kg/m^3]
C     AMU        (I)  dynamic viscosity                           [Pa s]
C     DT         (I)  time step, 0 = steady                          [s]
C     ICONV      (I)  c: 0 Stokes, 1 Navier-Stokes                   [-]
C     IVISC      (I)  0 Laplacian form, 1 stress form                [-]
C     RINV       (I)  1/r (axisymmetric) or 0 (planar)             [1/m]
C     SN(NEN)    (I)  shape functions                                [-]
C     DNX(2,NEN) (I)  dN/dx, dN/dy                                 [1/m]
C     VG(2)      (I)  velocity                                     [m/s]
C     AC(2)      (I)  convective velocity c v - w                  [m/s]
C     GV(2,2)    (I)  velocity gradient dv_i/dx_j                  [1/s]
C     PG         (I)  pressure                                      [Pa]
C     FG(2)      (I)  body force                                 [N/m^3]
C     VOG(2)     (I)  velocity at the start of the step            [m/s]
C     SKE(LDK,*) (IO) element tangent, contributions added           [*]
C     RE(*)      (IO) element residual, contributions added          [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER NEN, NDF, LDK, ICONV, IVISC
      DOUBLE PRECISION W, RHO, AMU, DT, RINV, SN(NEN), DNX(2,NEN)
      DOUBLE PRECISION VG(2), AC(2), GV(2,2), PG, FG(2), VOG(2)
      DOUBLE PRECISION SKE(LDK,*), RE(*)
      DOUBLE PRECISION ZERO, TWO
      PARAMETER (ZERO = 0.0D0, TWO = 2.0D0)
      DOUBLE PRECISION RDT, RC, SIGV(2,2), HOOP, DNA(2), VDN, GNN, AKIJ
      INTEGER I, J, IA, IB, JA, JB
C
      RDT = ZERO
      IF (DT .GT. ZERO) RDT = RHO/DT
      RC = RHO*DBLE(ICONV)
C     Viscous flux SIGV(i,j), contracted with dN_a/dx_j.
      DO I = 1, 2
         DO J = 1, 2
            SIGV(I,J) = AMU*GV(I,J)
            IF (IVISC .EQ. 1) SIGV(I,J) = SIGV(I,J) + AMU*GV(J,I)
         END DO
      END DO
      HOOP = AMU*RINV**2
      IF (IVISC .EQ. 1) HOOP = TWO*HOOP
C
      DO IA = 1, NEN
         JA = NDF*(IA - 1)
C        Pressure test direction: grad N_a plus the hoop part.
         DNA(1) = DNX(1,IA)
         DNA(2) = DNX(2,IA) + SN(IA)*RINV
         DO I = 1, 2
            RE(JA+I) = RE(JA+I) + W*(SN(IA)*(RDT*(VG(I) - VOG(I))
     &           + RHO*(GV(I,1)*AC(1) + GV(I,2)*AC(2)) - FG(I))
     &           + DNX(1,IA)*SIGV(I,1) + DNX(2,IA)*SIGV(I,2)
     &           - PG*DNA(I))
         END DO
         RE(JA+2) = RE(JA+2) + W*HOOP*SN(IA)*VG(2)
         DO IB = 1, NEN
            JB = NDF*(IB - 1)
            VDN = AC(1)*DNX(1,IB) + AC(2)*DNX(2,IB)
            GNN = DNX(1,IA)*DNX(1,IB) + DNX(2,IA)*DNX(2,IB)
            DO I = 1, 2
               DO J = 1, 2
                  AKIJ = RC*SN(IA)*SN(IB)*GV(I,J)
                  IF (IVISC .EQ. 1)
     &               AKIJ = AKIJ + AMU*DNX(J,IA)*DNX(I,IB)
                  IF (I .EQ. J) AKIJ = AKIJ + SN(IA)*(RDT*SN(IB)
     &                               + RHO*VDN) + AMU*GNN
                  SKE(JA+I,JB+J) = SKE(JA+I,JB+J) + W*AKIJ
               END DO
            END DO
            SKE(JA+2,JB+2) = SKE(JA+2,JB+2) + W*HOOP*SN(IA)*SN(IB)
         END DO
      END DO
      RETURN
      END
