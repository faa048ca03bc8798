! make bench-atmosphere-mesa (mk/atmosphere.mk), with MESA_DIR set to a built
! MESA 26.4.1: MESA's own atm_eval_T_tau_varying, through its public
! interface (atm_lib), on the problem of bench/atm_mesa.c (an ideal gas of mu
! = 0.6 with radiation, kappa = 2.5e-31 rho^(1/2) T^9; the Eddington and solar
! Hopf relations; Sun, K dwarf, giant; tau_base 2/3 and 100) at MESA's default
! atm_T_tau_errtol = 1e-7 and atm_T_tau_max_steps = 500. Prints the lines of
! bench/atm_mesa.c ("case ..."), its partials converted to ln Teff (at fixed
! R, M: L ~ Teff^4) and ln g (at fixed Teff: M at fixed R, L). The opacity
! calls are counted in kap; run with OMP_NUM_THREADS=1 (MESA computes its
! finite differences in OpenMP sections). Times: min of 21 runs of 5 calls.
! With the argument 'table' (make bench-atm-table): tau_base = 2/3 only, at
! errtol 1e-4, 1e-7 (its default) and 1e-10, with and without partials
! (skip_partials), one line per case read by bench/atm_reference.py --table:
!   mtable RELATION STAR TEFF LOGG TAUB PARTIALS ERRTOL CALLS US LNP
module drv_procs
  use const_def, only: dp, crad
  implicit none
  integer :: ncalls = 0
contains
  subroutine eos(lnP, lnT, lnRho, res, dres_dlnRho, dres_dlnT, ierr)
    real(dp), intent(in) :: lnP, lnT
    real(dp), intent(out) :: lnRho, res(:), dres_dlnRho(:), dres_dlnT(:)
    integer, intent(out) :: ierr
    real(dp) :: p, t, pgas
    p = exp(lnP); t = exp(lnT)
    pgas = p - crad * t**4 / 3
    res = 0; dres_dlnRho = 0; dres_dlnT = 0
    if (pgas <= 0) then
      ierr = -1; lnRho = 0; return
    end if
    lnRho = log(pgas * 0.6_dp * 1.66053906660d-24 / (1.380649d-16 * t))
    ierr = 0
  end subroutine eos
  subroutine kap(lnRho, lnT, res, dres_dlnRho, dres_dlnT, kappa, dlnkap_dlnRho, dlnkap_dlnT, ierr)
    real(dp), intent(in) :: lnRho, lnT, res(:), dres_dlnRho(:), dres_dlnT(:)
    real(dp), intent(out) :: kappa, dlnkap_dlnRho, dlnkap_dlnT
    integer, intent(out) :: ierr
    ncalls = ncalls + 1
    kappa = 2.5d-31 * exp(0.5_dp * lnRho + 9 * lnT)
    dlnkap_dlnRho = 0.5_dp; dlnkap_dlnT = 9
    ierr = 0
  end subroutine kap
end module drv_procs

program drv
  use const_def, only: dp, pi, boltz_sigma, standard_cgrav, msun
  use atm_def, only: ATM_T_TAU_EDDINGTON, ATM_T_TAU_SOLAR_HOPF
  use atm_lib, only: atm_eval_T_tau_varying
  use drv_procs
  implicit none
  character(len=10) :: names(3) = ['Sun       ', 'K_dwarf   ', 'giant     ']
  real(dp) :: teffs(3) = [5772d0, 4400d0, 4800d0], loggs(3) = [4.438d0, 4.6d0, 2.5d0], taubs(2) = [2d0/3d0, 100d0]
  character(len=10) :: rels(2) = ['eddington ', 'val_c     ']
  integer :: ids(2), ir, is, ib, ierr, k, rep, nrep, cnt
  real(dp) :: m, r, l, g, lnT, dlt(4), lnP, dlp(4), best
  integer(8) :: c0, c1, rate
  character(len=16) :: mode
  ids = [ATM_T_TAU_EDDINGTON, ATM_T_TAU_SOLAR_HOPF]
  nrep = 21
  mode = ''
  if (command_argument_count() >= 1) call get_command_argument(1, mode)
  if (mode == 'table') then
    call table()
    stop
  end if
  do ir = 1, 2
    do is = 1, 3
      do ib = 1, 2
        m = msun; g = 10**loggs(is)
        r = sqrt(standard_cgrav * m / g)
        l = 4 * pi * r**2 * boltz_sigma * teffs(is)**4
        ncalls = 0
        call atm_eval_T_tau_varying(taubs(ib), l, r, m, standard_cgrav, ids(ir), eos, kap, 1d-7, 500, .false., &
             teffs(is), lnT, dlt(1), dlt(2), dlt(3), dlt(4), lnP, dlp(1), dlp(2), dlp(3), dlp(4), ierr)
        if (ierr /= 0) stop 'atm failed'
        cnt = ncalls
        best = 1d300
        do rep = 1, nrep
          call system_clock(c0, rate)
          do k = 1, 5
            call atm_eval_T_tau_varying(taubs(ib), l, r, m, standard_cgrav, ids(ir), eos, kap, 1d-7, 500, .false., &
                 teffs(is), lnT, dlt(1), dlt(2), dlt(3), dlt(4), lnP, dlp(1), dlp(2), dlp(3), dlp(4), ierr)
          end do
          call system_clock(c1)
          best = min(best, (c1 - c0) * 1d6 / rate / 5)
        end do
        ! dlnP/dlnTeff at fixed R, M: L ~ Teff^4; dlnP/dlng at fixed Teff: M at fixed R and L.
        write(*, '(a, 1x, a, 1x, a, 1x, es24.17, 1x, es24.17, 1x, es24.17, 1x, i0, 1x, f10.2, 4(1x, es24.17))') &
             'case', trim(rels(ir)), trim(names(is)), teffs(is), loggs(is), taubs(ib), cnt, best, &
             lnP, 4 * l * dlp(1), dlp(3), dlp(4)
      end do
    end do
  end do
contains

  ! The cost and ln P of MESA's integration at three errtols, with and without partials.
  subroutine table()
    real(dp) :: errtols(3) = [1d-4, 1d-7, 1d-10]
    integer :: ie, ip
    logical :: skip
    do ir = 1, 2
      do is = 1, 3
        do ie = 1, 3
          do ip = 0, 1
            skip = ip == 0
            m = msun; g = 10**loggs(is)
            r = sqrt(standard_cgrav * m / g)
            l = 4 * pi * r**2 * boltz_sigma * teffs(is)**4
            ncalls = 0
            call atm_eval_T_tau_varying(taubs(1), l, r, m, standard_cgrav, ids(ir), eos, kap, errtols(ie), 500, skip, &
                 teffs(is), lnT, dlt(1), dlt(2), dlt(3), dlt(4), lnP, dlp(1), dlp(2), dlp(3), dlp(4), ierr)
            if (ierr /= 0) stop 'atm failed'
            cnt = ncalls
            best = 1d300
            do rep = 1, 7
              call system_clock(c0, rate)
              do k = 1, 5
                call atm_eval_T_tau_varying(taubs(1), l, r, m, standard_cgrav, ids(ir), eos, kap, errtols(ie), 500, skip, &
                     teffs(is), lnT, dlt(1), dlt(2), dlt(3), dlt(4), lnP, dlp(1), dlp(2), dlp(3), dlp(4), ierr)
              end do
              call system_clock(c1)
              best = min(best, (c1 - c0) * 1d6 / rate / 5)
            end do
            write(*, '(a, 1x, a, 1x, a, 3(1x, es24.17), 1x, a, 1x, es8.1, 1x, i0, 1x, f10.2, 1x, es24.17)') &
                 'mtable', trim(rels(ir)), trim(names(is)), teffs(is), loggs(is), taubs(1), &
                 merge('p   ', 'full', skip), errtols(ie), cnt, best, lnP
          end do
        end do
      end do
    end do
  end subroutine table
end program drv
