! ghd_driver: evaluates MFIX's GHD routine GHD_MODEL (model/GhdTheory/ghd.f, Garzo, Hrenya and
! Dufty, PRE 76, 031303/031304, 2007) at given points and prints one row per point.
! Our code: it contains no MFIX code and is linked against MFIX's unmodified routines and the
! stub modules of mfix_stubs.f90 (drag, compar, exit).  See README.md in this folder.
!
! Input (standard input), one point per line, free format:
!   s  x(1..s)  sig(1..s)  m(1..s)  alpha(i,j) for i <= j (11 12 .. 1s 22 .. ss)  phi
! x = mole fractions (normalised here), sig = diameters in units of sigma_s (the last species),
! m = masses in units of m_s, alpha = restitution, phi = total solid volume fraction
! (pi/6) n sum_i x_i sig_i^3 with the exact pi.  Lines starting with '#' are skipped.
!
! The point is handed to GHD_MODEL in the units sigma_s = m_s = T = 1: number densities
! n_i = x_i n, n = 6 phi/(pi sum_i x_i sig_i^3), volume fractions phii_i = (PI_MFIX/6) n_i
! sig_i^3, where PI_MFIX = 3.14159265458979323846 is the value of pi in MFIX's GHD sources
! (so that MFIX's n_i = 6 phii_i/(PI_MFIX sig_i^3) are the n_i above to rounding).
!
! Option -units sigma_s m_s T: the point is evaluated with these values of the units instead
! (the outputs, in MFIX's definitions, then carry those units; used to check the dimensions).
! Output: one row per point, %.15e, the columns named in the line printed by -header
! (all quantities in MFIX's own definitions, in the units above; sigma_i, m_i printed in
! absolute terms).  Where all alpha = 1 (then zeta0 = 0) the outputs that MFIX obtains from a
! singular linear system (lambda, DT, DF, Dij, Lij, Dq) are printed as NaN.
program ghd_driver
  use drag, only: F_GS
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  implicit none
  integer, parameter :: smax = 15
  double precision, parameter :: pi_exact = 3.14159265358979323846d0
  double precision, parameter :: pi_mfix = 3.14159265458979323846d0
  character(len=4096) :: line
  character(len=32) :: arg
  integer :: s, i, j, k, ios, npt
  double precision :: x(smax), sig(smax), mi(smax), alpha(smax, smax), phi, phii(smax)
  double precision :: n, ni(smax), m3, xs, nu_hs, phi_mfix
  double precision :: T, zeta0, zetau, Ti(smax), p, kappa, eta, DT(smax), DF(smax, smax)
  double precision :: lambda, Lij(smax, smax), Dij(smax, smax), Dq(smax, smax)
  double precision :: chi(smax, smax), hcs_res
  double precision, allocatable :: aa(:, :), dt_(:), df_(:, :), lij_(:, :), dij_(:, :), dq_(:, :)
  double precision, allocatable :: ti_(:), vals(:)
  double precision :: sig_u, m_u, T_u, nan
  logical :: header

  header = .false.
  sig_u = 1.d0
  m_u = 1.d0
  T_u = 1.d0
  k = 1
  do while (k <= command_argument_count())
    call get_command_argument(k, arg)
    if (trim(arg) == '-header') then
      header = .true.
    else if (trim(arg) == '-units') then
      call get_command_argument(k + 1, arg)
      read(arg, *) sig_u
      call get_command_argument(k + 2, arg)
      read(arg, *) m_u
      call get_command_argument(k + 3, arg)
      read(arg, *) T_u
      k = k + 3
    else
      stop 'ghd_driver: options are -header and -units sigma_s m_s T'
    end if
    k = k + 1
  end do
  nan = ieee_value(nan, ieee_quiet_nan)
  allocate(F_GS(1, smax))
  F_GS = 0.d0
  npt = 0
  do
    read(*, '(a)', iostat=ios) line
    if (ios /= 0) exit
    if (len_trim(line) == 0) cycle
    if (line(1:1) == '#') cycle
    read(line, *, iostat=ios) s
    if (ios /= 0 .or. s < 1 .or. s > smax) stop 'ghd_driver: bad number of species s'
    read(line, *, iostat=ios) s, x(1:s), sig(1:s), mi(1:s), ((alpha(i, j), j = i, s), i = 1, s), phi
    if (ios /= 0) stop 'ghd_driver: a point line needs s, x(s), sig(s), m(s), alpha(i<=j), phi'
    do i = 1, s
      do j = 1, i - 1
        alpha(i, j) = alpha(j, i)
      end do
    end do
    xs = sum(x(1:s))
    x(1:s) = x(1:s)/xs
    sig(1:s) = sig(1:s)*sig_u
    mi(1:s) = mi(1:s)*m_u
    m3 = sum(x(1:s)*sig(1:s)**3)
    n = 6.d0*phi/(pi_exact*m3)
    ni(1:s) = x(1:s)*n
    phii(1:s) = pi_mfix/6.d0*ni(1:s)*sig(1:s)**3
    phi_mfix = sum(phii(1:s))
    T = T_u
    nu_hs = n*sig(s)**2*sqrt(2.d0*T/mi(s))

    allocate(aa(s, s), dt_(s), df_(s, s), lij_(s, s), dij_(s, s), dq_(s, s), ti_(s))
    aa = alpha(1:s, 1:s)
    call GHD_MODEL(s, sig(1:s), 1, aa, mi(1:s), phii(1:s), T, zeta0, zetau, ti_, p, kappa, &
                   eta, dt_, df_, lambda, lij_, dij_, dq_)
    Ti(1:s) = ti_
    DT(1:s) = dt_
    DF(1:s, 1:s) = df_
    Lij(1:s, 1:s) = lij_
    Dij(1:s, 1:s) = dij_
    Dq(1:s, 1:s) = dq_
    do i = 1, s
      do j = 1, s
        call chi_ij_GHD(s, i, j, sig(1:s), phi_mfix, ni(1:s), chi(i, j))
      end do
    end do
    call hcs_residual(s, ni, sig, mi, aa, chi, Ti, hcs_res)
    if (hcs_res > 1.d-12) write(0, '(a,i0,a,es10.3)') 'ghd_driver: point ', npt + 1, &
      ': HCS partial cooling rates differ by ', hcs_res
    deallocate(aa, dt_, df_, lij_, dij_, dq_, ti_)
    if (all(alpha(1:s, 1:s) == 1.d0)) then
      ! all alpha = 1: zeta0 = 0 and MFIX solves (nu - zeta0) D^T = b etc. with a singular
      ! matrix (ludcmp replaces a zero pivot by 1e-20, or pivots on rounding noise); those
      ! outputs carry no information
      lambda = nan
      DT(1:s) = nan
      DF(1:s, 1:s) = nan
      Dij(1:s, 1:s) = nan
      Lij(1:s, 1:s) = nan
      Dq(1:s, 1:s) = nan
    end if

    npt = npt + 1
    if (header) call print_header(s)
    header = .false.
    allocate(vals(0))
    vals = [dble(s), x(1:s), sig(1:s), mi(1:s), ((alpha(i, j), j = i, s), i = 1, s), phi, &
            phi_mfix, n, nu_hs, ni(1:s), ((chi(i, j), j = i, s), i = 1, s), Ti(1:s), &
            zeta0, zetau, p, eta, kappa, lambda, DT(1:s), &
            ((DF(i, j), j = 1, s), i = 1, s), ((Dij(i, j), j = 1, s), i = 1, s), &
            ((Lij(i, j), j = 1, s), i = 1, s), ((Dq(i, j), j = 1, s), i = 1, s), hcs_res]
    write(*, '(*(es23.15e3,:,1x))') vals
    deallocate(vals)
  end do

contains

  ! The partial cooling rates of Maxwellians at the temperatures GHD_MODEL returned (our own
  ! expression, GHD 031303 eq. for zeta_i^(0) with a2 = 0): max_i |zeta_i - zeta_1|,
  ! zero when MFIX's Newton iteration for the HCS converged; relative to the largest pair
  ! collision frequency (the rates themselves vanish for alpha = 1).
  subroutine hcs_residual(s, ni, sig, mi, alpha, chi, Ti, res)
    integer, intent(in) :: s
    double precision, intent(in) :: ni(:), sig(:), mi(:), alpha(:, :), chi(:, :), Ti(:)
    double precision, intent(out) :: res
    double precision :: z(s), zs, sij, mji, g
    integer :: i, j
    zs = 0.d0
    do i = 1, s
      z(i) = 0.d0
      do j = 1, s
        sij = 0.5d0*(sig(i) + sig(j))
        mji = mi(j)/(mi(i) + mi(j))
        g = sqrt(2.d0*(Ti(i)/mi(i) + Ti(j)/mi(j)))
        zs = max(zs, 8.d0*sqrt(pi_exact)/3.d0*ni(j)*chi(i, j)*sij**2*mji*(1.d0 + alpha(i, j))*g)
        z(i) = z(i) + ni(j)*chi(i, j)*sij**2*mji*(1.d0 + alpha(i, j))*g &
               *(1.d0 - 0.5d0*mji*(1.d0 + alpha(i, j))*(1.d0 + mi(i)*Ti(j)/(mi(j)*Ti(i))))
      end do
      z(i) = z(i)*8.d0*sqrt(pi_exact)/3.d0
    end do
    res = maxval(abs(z - z(1)))/zs
  end subroutine hcs_residual

  subroutine print_header(s)
    integer, intent(in) :: s
    character(len=16) :: c
    character(len=8192) :: h
    integer :: i, j
    h = '# columns: s'
    do i = 1, s
      write(c, '(a,i0)') 'x', i
      h = trim(h)//' '//c
    end do
    do i = 1, s
      write(c, '(a,i0)') 'sigma', i
      h = trim(h)//' '//c
    end do
    do i = 1, s
      write(c, '(a,i0)') 'm', i
      h = trim(h)//' '//c
    end do
    do i = 1, s
      do j = i, s
        write(c, '(a,2i1)') 'alpha', i, j
        h = trim(h)//' '//c
      end do
    end do
    h = trim(h)//' phi phi_mfix n nu_HS'
    do i = 1, s
      write(c, '(a,i0)') 'n', i
      h = trim(h)//' '//c
    end do
    do i = 1, s
      do j = i, s
        write(c, '(a,2i1)') 'chi', i, j
        h = trim(h)//' '//c
      end do
    end do
    do i = 1, s
      write(c, '(a,i0)') 'T', i
      h = trim(h)//' '//c
    end do
    h = trim(h)//' zeta0 zetaU p eta kappa lambda'
    do i = 1, s
      write(c, '(a,i0)') 'DT', i
      h = trim(h)//' '//c
    end do
    call matrix_names(h, 'DF', s)
    call matrix_names(h, 'Dij', s)
    call matrix_names(h, 'Lij', s)
    call matrix_names(h, 'Dq', s)
    h = trim(h)//' hcs_residual'
    write(*, '(a)') trim(h)
  end subroutine print_header

  subroutine matrix_names(h, name, s)
    character(len=*), intent(inout) :: h
    character(len=*), intent(in) :: name
    integer, intent(in) :: s
    character(len=16) :: c
    integer :: i, j
    do i = 1, s
      do j = 1, s
        write(c, '(a,a,2i1)') name, '_', i, j
        h = trim(h)//' '//c
      end do
    end do
  end subroutine matrix_names
end program ghd_driver
