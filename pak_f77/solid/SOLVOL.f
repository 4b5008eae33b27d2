      SUBROUTINE SOLVOL(IMAT, IFORM, ABULK, TH, THBAR, PE, Q, QQ)
C-----------------------------------------------------------------------
C     Purpose: coefficients of the volumetric stress at a Gauss point,
C     P_vol = Q dtheta/dF, A_vol = Q d2theta/dFdF + QQ dtheta/dF x
C     dtheta/dF, for the three formulations:
C     0 displacement:    Q = U'(theta),    QQ = U''(theta);
C     1 mean dilatation: Q = U'(theta_bar), QQ = 0 (the element term
C                        U''(theta_bar)/V0 g g^T is added by SOL4Q);
C     2 incompressible:  Q = PE,            QQ = 0.
C     U(theta) = lambda/2 theta^2 (SVK, theta = tr E) or
C     kappa/2 (theta - 1)^2 (the other laws, theta = J).
C
C     IMAT       (I)  material law, IMSVK .. IMLAST (SOLPAR.inc)     [-]
C     IFORM      (I)  formulation 0, 1 or 2                          [-]
C     ABULK      (I)  lambda (SVK) or kappa (the other laws)       [Pa]
C     TH         (I)  theta at the Gauss point                       [-]
C     THBAR      (I)  element average of theta (IFORM = 1 only)      [-]
C     PE         (I)  element pressure multiplier (IFORM = 2 only)  [Pa]
C     Q          (O)  multiplier of dtheta/dF                       [Pa]
C     QQ         (O)  multiplier of dtheta/dF x dtheta/dF           [Pa]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IMAT, IFORM
      DOUBLE PRECISION ABULK, TH, THBAR, PE, Q, QQ
      DOUBLE PRECISION ZERO
      PARAMETER (ZERO = 0.0D0)
C
      QQ = ZERO
      IF (IFORM .EQ. IFDISP) THEN
         CALL SOLUVO(IMAT, ABULK, TH, Q, QQ)
      ELSE IF (IFORM .EQ. IFMEAN) THEN
         CALL SOLUVO(IMAT, ABULK, THBAR, Q, QQ)
         QQ = ZERO
      ELSE
         Q = PE
      END IF
      RETURN
      END
