! ghd_bench: the timing driver of MFIX's GHD routines (model/GhdTheory/*.f) for the side-by-side
! benchmark of immix's Enskog closure (tests/bench_enskog.c, `MFIX=/path/to/mfix make bench`).
! Our code: it contains no MFIX code; it is linked, in a temporary folder outside the
! repository, against MFIX's unmodified routines and the stub modules of mfix_stubs.f90.
!
! Usage: ghd_bench same|full CELLS [K1 K2 ...]
! CELLS (written by bench_enskog): line 1 "s ncell"; line 2 the diameters sigma_i [m], the
! material densities rho_i [kg/m^3] and alpha_ij (upper triangle row by row); then one line
! per cell "phi_1 .. phi_s T" (volume fractions, granular temperature T in J).
! Per cell, as MFIX's caller TRANSPORT_COEFF_GHD sets them up: sigmai = sigma_i,
! mi = (pi/6) sigma_i^3 rho_i, phii = phi_i, T.
!
! Modes (what is timed per cell):
!  same  MFIX's routines for the coefficients immix's closure computes (p, eta, bulk viscosity
!        kappa, lambda, D^T_i, zeta0, zeta_U, T_i), called as GHD_MODEL calls them:
!        chi_ij_GHD (s^2 calls), cooling_rate (HCS Newton: MNEWT, FUNC_JACOBI_EVAL, ludcmp,
!        lubksb), cooling_rate_tc, pressure, bulk_viscosity, shear_viscosity,
!        thermal_diffusivity, thermal_conductivity; the few set-up lines of GHD_MODEL (n_i, m,
!        v0, mu_ij, sigma_ij, T_i from theta_i, zeta0, beta_ij; README.md sect. 1) are written
!        here.  GHD_MODEL's remaining routines (mass_mobility, ordinary_diff, thermal_mobility,
!        dufour_coeff: D^F, D_ij, L_ij, D^q, which immix's closure does not compute) and its
!        scaling by the drag factor (1 when F_GS = 0) are left out.
!  full  GHD_MODEL itself (everything, as MFIX calls it per cell).  MFIX's GHD does not support
!        s = 1 (README.md E4): one species is then passed as two identical halves.
! Each mode runs the loop over all cells twice (the first pass touches the output arrays, as
! in bench_enskog) and times the second with cpu_time.
!
! Output: "mfix MODE s S cells N cpu SECONDS rate EVALS_PER_CPU_SECOND checksum SUM_ETA", then
! for the cells K1 K2 ... (0-based; default 0 1 2; at most 8)
! "cell K p eta kappa lambda zeta0 zetaU T_1..T_s DT_1..DT_s" (SI, %.17g),
! then (mode same, s >= 2) "verify MAXREL": the largest relative difference of these outputs from
! GHD_MODEL's own for those cells (the set-up lines above reproduce GHD_MODEL's).
program ghd_bench
  use drag, only: F_GS
  implicit none
  integer, parameter :: smax = 15
  double precision, parameter :: pi = 3.14159265358979323846d0      ! the caller's pi (masses)
  double precision, parameter :: pi_mfix = 3.14159265458979323846d0 ! the pi of GhdTheory/*.f
  character(len=16) :: mode
  character(len=4096) :: path
  character(len=32) :: arg
  integer :: s, ncell, i, j, k, pass, u, ios, ncheck, chk(8), c
  double precision :: sigma_i(smax), rho_i(smax), alpha(smax, smax), mi(smax)
  double precision, allocatable :: phi(:, :), T(:), out(:, :)
  double precision :: c0, c1, checksum, worst
  double precision :: v(6 + 2*smax), w(6 + 2*smax)

  if (command_argument_count() < 2 .or. command_argument_count() > 10) &
    stop 'usage: ghd_bench same|full CELLS [K1 .. K8]'
  call get_command_argument(1, mode)
  call get_command_argument(2, path)
  ncheck = command_argument_count() - 2
  chk(1:3) = [0, 1, 2]
  do c = 1, ncheck
    call get_command_argument(2 + c, arg)
    read(arg, *, iostat=ios) chk(c)
    if (ios /= 0) stop 'ghd_bench: a cell index K is an integer'
  end do
  if (ncheck == 0) ncheck = 3
  if (mode /= 'same' .and. mode /= 'full') stop 'ghd_bench: mode is same or full'
  open(newunit=u, file=trim(path), status='old', action='read', iostat=ios)
  if (ios /= 0) stop 'ghd_bench: cannot open the cells file'
  read(u, *) s, ncell
  if (s < 1 .or. s > smax/2 .or. ncell < 1) stop 'ghd_bench: bad s or ncell'
  read(u, *) sigma_i(1:s), rho_i(1:s), ((alpha(i, j), j = i, s), i = 1, s)
  do i = 1, s
    do j = 1, i - 1
      alpha(i, j) = alpha(j, i)
    end do
    mi(i) = pi/6.d0*sigma_i(i)**3*rho_i(i)
  end do
  allocate(phi(s, ncell), T(ncell), out(6 + 2*s, ncell))
  do k = 1, ncell
    read(u, *) phi(1:s, k), T(k)
  end do
  close(u)
  allocate(F_GS(1, 2*smax))
  F_GS = 0.d0

  do pass = 1, 2
    call cpu_time(c0)
    if (mode == 'same') then
      do k = 1, ncell
        call cell_same(s, sigma_i, alpha, mi, phi(:, k), T(k), out(:, k))
      end do
    else
      do k = 1, ncell
        call cell_full(s, sigma_i, alpha, mi, phi(:, k), T(k), out(:, k))
      end do
    end if
    call cpu_time(c1)
  end do
  checksum = sum(out(2, :))
  write(*, '(a,a,a,i0,a,i0,a,es12.5,a,es12.5,a,es23.16)') 'mfix ', trim(mode), ' s ', s, &
    ' cells ', ncell, ' cpu ', c1 - c0, ' rate ', ncell/max(c1 - c0, 1.d-9), ' checksum ', checksum
  worst = 0.d0
  do c = 1, ncheck
    k = chk(c) + 1
    if (k < 1 .or. k > ncell) stop 'ghd_bench: a cell index K is outside 0 .. ncell-1'
    write(*, '(a,i0,*(1x,es25.17e3))') 'cell ', k - 1, out(:, k)
    if (mode == 'same' .and. s >= 2) then
      call cell_full(s, sigma_i, alpha, mi, phi(:, k), T(k), w(1:6 + 2*s))
      v(1:6 + 2*s) = out(:, k)
      do i = 1, 6 + 2*s
        if (v(i) /= w(i)) worst = max(worst, abs(v(i) - w(i))/max(abs(w(i)), 1.d-300))
      end do
    end if
  end do
  if (mode == 'same' .and. s >= 2) write(*, '(a,es10.3)') 'verify ', worst

contains

  ! MFIX's routines for p, eta, kappa, lambda, D^T, zeta0, zeta_U, T_i, with GHD_MODEL's set-up
  ! (README.md sect. 1); o = (p, eta, kappa, lambda, zeta0, zetaU, T_1..T_s, DT_1..DT_s)
  subroutine cell_same(s, sigmai, alpha_, mi, phii, Tm, o)
    integer, intent(in) :: s
    double precision, intent(in) :: sigmai(:), alpha_(:, :), mi(:), phii(:), Tm
    double precision, intent(out) :: o(:)
    double precision :: ni(s), rhoi(s), n, rho, m, phit, v0, mu(s, s), sg(s, s), chi(s, s)
    double precision :: theta(s), Ti(s), beta(s, s), zeta0, zetau, p, kappa, eta, DT(s), nu(s, s)
    double precision :: lambda, omega(s, s), gammaij(s, s), lambdai(s), aa(s, s), si(s), ms(s)
    double precision :: z
    integer :: i, j
    aa = alpha_(1:s, 1:s)
    si = sigmai(1:s)
    ms = mi(1:s)
    phit = 0.d0
    n = 0.d0
    rho = 0.d0
    m = 0.d0
    do i = 1, s
      phit = phit + phii(i)
      ni(i) = 6.d0*phii(i)/(pi_mfix*si(i)**3)
      n = n + ni(i)
      rhoi(i) = ms(i)*ni(i)
      rho = rho + rhoi(i)
      m = m + ms(i)
    end do
    m = m/dble(s)
    v0 = sqrt(2.d0*Tm/m)
    do i = 1, s
      do j = 1, s
        mu(i, j) = ms(i)/(ms(i) + ms(j))
        sg(i, j) = 0.5d0*(si(i) + si(j))
        call chi_ij_GHD(s, i, j, si, phit, ni, chi(i, j))
      end do
    end do
    call cooling_rate(s, ms, ni, n, m, Ti, Tm, chi, si, aa, rhoi, theta)
    Ti = ms*Tm/(m*theta)
    ! zeta0 = zeta_1^(0) of the Maxwellian HCS (README.md sect. 2), in theta_i = m_i T/(m T_i)
    z = 0.d0
    do j = 1, s
      z = z + chi(1, j)*ni(j)*mu(j, 1)*sg(1, j)**2*(1.d0 + aa(1, j)) &
          *sqrt((theta(1) + theta(j))/(theta(1)*theta(j))) &
          *(1.d0 - 0.5d0*mu(j, 1)*(1.d0 + aa(1, j))*(theta(1) + theta(j))/theta(j))
    end do
    zeta0 = 8.d0/3.d0*sqrt(2.d0*pi_mfix*Tm/m)*z
    do i = 1, s
      do j = 1, s
        beta(i, j) = mu(i, j)*theta(j) - mu(j, i)*theta(i)
      end do
    end do
    call cooling_rate_tc(s, ms, si, aa, ni, n, v0, mu, sg, chi, Tm, zeta0, theta, Ti, zetau)
    call pressure(s, aa, ni, n, mu, sg, chi, Tm, Ti, p)
    call bulk_viscosity(s, ms, aa, ni, v0, mu, sg, chi, theta, kappa)
    call shear_viscosity(s, ms, si, aa, ni, v0, mu, sg, chi, beta, zeta0, theta, Ti, kappa, eta)
    call thermal_diffusivity(s, aa, ni, ms, rho, v0, mu, sg, chi, zeta0, theta, Ti, p, DT, nu)
    call thermal_conductivity(s, ms, Tm, si, aa, ni, rho, v0, mu, sg, chi, beta, zeta0, theta, &
                              Ti, DT, lambda, omega, gammaij, lambdai)
    o(1:6) = [p, eta, kappa, lambda, zeta0, zetau]
    o(7:6 + s) = Ti
    o(7 + s:6 + 2*s) = DT
  end subroutine cell_same

  ! GHD_MODEL as MFIX calls it (s = 1: two identical halves); o as in cell_same
  subroutine cell_full(s, sigmai, alpha_, mi, phii, Tm, o)
    integer, intent(in) :: s
    double precision, intent(in) :: sigmai(:), alpha_(:, :), mi(:), phii(:), Tm
    double precision, intent(out) :: o(:)
    integer :: q
    double precision :: zeta0, zetau, p, kappa, eta, lambda
    double precision :: si(max(s, 2)), ms(max(s, 2)), ph(max(s, 2)), aa(max(s, 2), max(s, 2))
    double precision :: Ti(max(s, 2)), DT(max(s, 2))
    double precision, dimension(max(s, 2), max(s, 2)) :: DF, Lij, Dij, Dq
    if (s == 1) then
      q = 2
      si = sigmai(1)
      ms = mi(1)
      ph = 0.5d0*phii(1)
      aa = alpha_(1, 1)
    else
      q = s
      si = sigmai(1:s)
      ms = mi(1:s)
      ph = phii(1:s)
      aa = alpha_(1:s, 1:s)
    end if
    call GHD_MODEL(q, si, 1, aa, ms, ph, Tm, zeta0, zetau, Ti, p, kappa, eta, DT, DF, lambda, &
                   Lij, Dij, Dq)
    o(1:6) = [p, eta, kappa, lambda, zeta0, zetau]
    o(7:6 + s) = Ti(1:s)
    o(7 + s:6 + 2*s) = DT(1:s)
    if (s == 1) o(8) = DT(1) + DT(2) ! j = j_1 + j_2 of the two halves
  end subroutine cell_full
end program ghd_bench
