      SUBROUTINE FLRMOM(RHO, DT, ICONV, IVSTR, UE, SN, DNX, DM, VG, AC,
     &                  GV, GP, FG, VOG, RM, DRM)
C-----------------------------------------------------------------------
C     Purpose: strong momentum residual at a Gauss point and its
C     derivative with respect to the 12 element unknowns,
C       R_M = rho ((v - v_old)/dt + grad v . a) - div(visc)
C             + grad p - f,   a = c v - w (w the mesh velocity).
C     The mass term is absent when DT = 0, div(visc) when IVSTR = 0.
C
C     RHO        (I)  density                                   [kg/m^3]
C     DT         (I)  time step, 0 = steady                          [s]
C     ICONV      (I)  c: 0 Stokes, 1 Navier-Stokes                   [-]
C     IVSTR      (I)  1: include div(visc) (matrix DM)               [-]
C     UE(3,4)    (I)  nodal vx, vy, p                          [m/s, Pa]
C     SN(4)      (I)  shape functions                                [-]
C     DNX(2,4)   (I)  dN/dx, dN/dy                                 [1/m]
C     DM(2,2,4)  (I)  strong viscous operator (FLDVIS)        [Pa s/m^2]
C     VG(2)      (I)  velocity                                     [m/s]
C     AC(2)      (I)  convective velocity c v - w                  [m/s]
C     GV(2,2)    (I)  velocity gradient dv_i/dx_j                  [1/s]
C     GP(2)      (I)  pressure gradient                           [Pa/m]
C     FG(2)      (I)  body force                                 [N/m^3]
C     VOG(2)     (I)  velocity at the start of the step            [m/s]
C     RM(2)      (O)  strong momentum residual                   [N/m^3]
C     DRM(2,12)  (O)  dRM/dUE, columns node-major (vx, vy, p)        [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INTEGER ICONV, IVSTR
      DOUBLE PRECISION RHO, DT, UE(3,4), SN(4), DNX(2,4), DM(2,2,4)
      DOUBLE PRECISION VG(2), AC(2), GV(2,2), GP(2), FG(2), VOG(2)
      DOUBLE PRECISION RM(2), DRM(2,12)
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
      DOUBLE PRECISION RDT, RC, VDN
      INTEGER I, J, IB, JB
C
      RDT = ZERO
      IF (DT .GT. ZERO) RDT = RHO/DT
      RC = RHO*DBLE(ICONV)
      DO I = 1, 2
         RM(I) = RDT*(VG(I) - VOG(I))
     &         + RHO*(GV(I,1)*AC(1) + GV(I,2)*AC(2)) + GP(I) - FG(I)
      END DO
      DO IB = 1, 4
         JB = 3*(IB - 1)
         VDN = AC(1)*DNX(1,IB) + AC(2)*DNX(2,IB)
         DO I = 1, 2
            DO J = 1, 2
               DRM(I,JB+J) = RC*SN(IB)*GV(I,J)
            END DO
            DRM(I,JB+I) = DRM(I,JB+I) + RDT*SN(IB) + RHO*VDN
            DRM(I,JB+3) = DNX(I,IB)
         END DO
         IF (IVSTR .EQ. 1) THEN
            DO I = 1, 2
               DO J = 1, 2
                  RM(I) = RM(I) - DM(I,J,IB)*UE(J,IB)
                  DRM(I,JB+J) = DRM(I,JB+J) - DM(I,J,IB)
               END DO
            END DO
         END IF
      END DO
      RETURN
      END
