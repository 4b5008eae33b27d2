      SUBROUTINE FLTAU(RHO, AMU, DT, IDT, TSCAL, CI, VG, H, DHDV,
     &                 TAUM, DTAUDV)
C-----------------------------------------------------------------------
C     Purpose: stabilisation parameter of the PSPG/SUPG terms and its
C     derivative with respect to the Gauss-point velocity,
C       TAUM = TSCAL * [ (2 rho |v|/h)^2 + (CI mu/h^2)^2
C                        + IDT (2 rho/dt)^2 ]^(-1/2).
C     TAUM has units time/density [s m^3/kg]: it is tau/rho with tau
C     [s] the usual intrinsic time. PSPG weights the momentum residual
C     with TAUM grad q, SUPG with rho TAUM (v . grad w) = tau v.grad w.
C     H may depend on the velocity (DHDV, option 3), through the chain
C     rule that dependence is included in DTAUDV.
C
C     RHO        (I)  density (>= 0)                            [kg/m^3]
C     AMU        (I)  dynamic viscosity (> 0)                     [Pa s]
C     DT         (I)  time step, 0 = steady                          [s]
C     IDT        (I)  1: include the (2 rho/dt)^2 term (if DT > 0)   [-]
C     TSCAL      (I)  scale factor of tau                            [-]
C     CI         (I)  inverse-estimate constant of the viscous term  [-]
C     VG(2)      (I)  velocity at the Gauss point                  [m/s]
C     H          (I)  element size                                   [m]
C     DHDV(2)    (I)  dH/dVG (zero unless H depends on velocity)     [s]
C     TAUM       (O)  stabilisation parameter                 [s m^3/kg]
C     DTAUDV(2)  (O)  dTAUM/dVG                             [s^2 m^2/kg]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION RHO, AMU, DT, TSCAL, CI, VG(2), H, DHDV(2)
      DOUBLE PRECISION TAUM, DTAUDV(2)
      INTEGER IDT
      DOUBLE PRECISION ZERO, HALF, TWO, FOUR, EIGHT
      PARAMETER (ZERO = 0.0D0, HALF = 0.5D0, TWO = 2.0D0, FOUR = 4.0D0)
      PARAMETER (EIGHT = 8.0D0)
      DOUBLE PRECISION V2, Q, DQDH, DQDV(2)
      INTEGER J
C
      V2 = VG(1)**2 + VG(2)**2
      Q = (TWO*RHO/H)**2*V2 + (CI*AMU/H**2)**2
      IF (IDT .EQ. 1 .AND. DT .GT. ZERO) Q = Q + (TWO*RHO/DT)**2
      DQDH = -EIGHT*RHO**2*V2/H**3 - FOUR*(CI*AMU)**2/H**5
      TAUM = TSCAL/SQRT(Q)
      DO J = 1, 2
         DQDV(J) = EIGHT*RHO**2*VG(J)/H**2 + DQDH*DHDV(J)
         DTAUDV(J) = -HALF*TAUM*DQDV(J)/Q
      END DO
      RETURN
      END
