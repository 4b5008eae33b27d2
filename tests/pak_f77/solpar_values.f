      SUBROUTINE SOLPVL(IVAL)
C-----------------------------------------------------------------------
C     Purpose: the values of the named constants of SOLPAR.inc, in a
C     fixed order, for tests/pak_f77/test_solpar_mirror (which compares
C     them with api_f95/model/material_laws.f90). Test helper only.
C
C     IVAL(23)   (O)  NSPRM, NSOPT, IPRHO, IPYNG, IPNU, IPETA, IPBX,
C                     IPBY, IPLAW, NPLAW, IOMAT, IOGEO, IOFRM, IMSVK,
C                     IMNH, IMNHKV, IMMR, IMLAST, IGPLAN, IGAXI,
C                     IFDISP, IFMEAN, IFINC                          [-]
C-----------------------------------------------------------------------
      IMPLICIT NONE
      INCLUDE 'SOLPAR.inc'
      INTEGER IVAL(23)
      IVAL(1) = NSPRM
      IVAL(2) = NSOPT
      IVAL(3) = IPRHO
      IVAL(4) = IPYNG
      IVAL(5) = IPNU
      IVAL(6) = IPETA
      IVAL(7) = IPBX
      IVAL(8) = IPBY
      IVAL(9) = IPLAW
      IVAL(10) = NPLAW
      IVAL(11) = IOMAT
      IVAL(12) = IOGEO
      IVAL(13) = IOFRM
      IVAL(14) = IMSVK
      IVAL(15) = IMNH
      IVAL(16) = IMNHKV
      IVAL(17) = IMMR
      IVAL(18) = IMLAST
      IVAL(19) = IGPLAN
      IVAL(20) = IGAXI
      IVAL(21) = IFDISP
      IVAL(22) = IFMEAN
      IVAL(23) = IFINC
      RETURN
      END
