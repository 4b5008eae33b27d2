      SUBROUTINE FLU9PC(W, RINV, SN, DNX, GV, VG, PSI, SKE, RE)
C-----------------------------------------------------------------------
C     Purpose: add the continuity rows of the 9-node Q2/P1disc fluid
C     quad FLU9Q at one Gauss point,
C       R_k = int psi_k div v,  div v = v_x,x + v_y,y + v_y/r
C     (k = 1..3, psi = (1, x - xc, y - yc)), their velocity columns,
C     and the pressure columns of the momentum rows, the derivative of
C     - int p (dN_a/dx_i + d_i2 N_a/r) (whose residual FLGMOM adds), so
C     that the Stokes tangent is [A -B^T; B 0]. Row/column 18+k is
C     pressure dof k; velocity row of component i of node a:
C     2(a-1)+i. Planar: RINV = 0.
C
C     W          (I)  integration weight (w det J, times r if axi)
C                                                           [m^2 or m^3]
C     RINV       (I)  1/r (axisymmetric) or 0 (planar)             [1/m]
C     SN(9)      (I)  shape functions                                [-]
C     DNX(2,9)   (I)  dN/dx, dN/dy                                 [1/m]
C     GV(2,2)    (I)  velocity gradient dv_i/dx_j                  [1/s]
C     VG(2)      (I)  velocity                                     [m/s]
C     PSI(3)     (I)  pressure basis at the point             [-, m, m]
C     SKE(21,21) (IO) element tangent, contributions added           [*]
C     RE(21)     (IO) element residual, contributions added          [*]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      DOUBLE PRECISION W, RINV, SN(9), DNX(2,9), GV(2,2), VG(2), PSI(3)
      DOUBLE PRECISION SKE(21,21), RE(21)
C     Number of velocity unknowns (pressure dofs follow them).
      INTEGER NVEL
      PARAMETER (NVEL = 18)
      DOUBLE PRECISION DIVV, DNA(2)
      INTEGER I, K, IA, JA
C
      DIVV = GV(1,1) + GV(2,2) + VG(2)*RINV
      DO K = 1, 3
         RE(NVEL+K) = RE(NVEL+K) + W*PSI(K)*DIVV
      END DO
      DO IA = 1, 9
         JA = 2*(IA - 1)
C        div of the test function N_a e_i (with its hoop part).
         DNA(1) = DNX(1,IA)
         DNA(2) = DNX(2,IA) + SN(IA)*RINV
         DO I = 1, 2
            DO K = 1, 3
               SKE(JA+I,NVEL+K) = SKE(JA+I,NVEL+K) - W*DNA(I)*PSI(K)
               SKE(NVEL+K,JA+I) = SKE(NVEL+K,JA+I) + W*PSI(K)*DNA(I)
            END DO
         END DO
      END DO
      RETURN
      END
