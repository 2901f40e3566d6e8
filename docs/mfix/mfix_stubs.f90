! Stub modules for building MFIX's GHD routines (model/GhdTheory/*.f) outside MFIX.
! Our code, not MFIX's: only the three module names and the variables those routines use.
!   drag   : F_GS(ijk, m), the gas-solids drag of cell ijk; GHD_MODEL adds it into the
!            low-density scaling factor 1 + 2 eta Beta/(rho sum_i n_i T_i).  Zero here:
!            a granular gas without interstitial fluid (scale factor exactly 1).
!   compar : myPE, PE_IO (ludcmp's error message is printed on the I/O rank only).
!   exit   : mfix_exit, called by ludcmp on a singular matrix; here it stops the driver.
module drag
  implicit none
  double precision, allocatable :: F_GS(:, :)
end module drag

module compar
  implicit none
  integer :: myPE = 0, PE_IO = 0
end module compar

module exit
  implicit none
contains
  subroutine mfix_exit(myid)
    integer, intent(in) :: myid
    write(0, '(a,i0)') 'mfix_exit called (singular matrix in ludcmp) on rank ', myid
    stop 2
  end subroutine mfix_exit
end module exit
