! Stand-in of MESA's run_star_support, for `make test` only: the one
! routine the work directory's src/run.f90 calls.
module run_star_support
  implicit none
contains
  subroutine do_read_star_job(inlist, ierr)
    character(len=*), intent(in) :: inlist
    integer, intent(out) :: ierr
    logical :: there
    inquire (file=inlist, exist=there)
    ierr = merge(0, -1, there)
  end subroutine do_read_star_job
end module run_star_support
