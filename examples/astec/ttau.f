      subroutine ttau(tau,ams,ars,als,x,z,t,qhopf,dqhopf,
     *  dtrs,dtls,dttau)
c
c  ASTEC's T(tau) routine, from trampedach: a drop-in replacement for
c  prg/ttau.nnz.d.f with the same interface and common-block contract.
c
c  in:  tau (Rosseland optical depth), ams (mass, g), ars (radius, cm),
c       als (luminosity, erg/s), x, z (the relation does not use them:
c       it is the process's, TRAMPEDACH_TTAU or TTAU_SET_RELATION,
c       default the grid; with ars > 0, x and z are the surface X and Z
c       that ASTEC passes, its xh and zatmos of common/heavy/, used only
c       for the metallicity note below)
c  out: t (K), qhopf = q(tau), dqhopf = dq/dtau, dtrs = dlog T/dlog R,
c       dtls = dlog T/dlog L, dttau = dlog T/dlog tau at fixed M, R, L;
c       d2q/dtau2 in the first word of common/cqhopf/.
c
c  T**4 = 3/4 Teff**4 (tau + q) with Teff from L and R through ASTEC's own
c  constants (cteff = 0.75/(pi*clight*car), as ASTEC's routine has it):
c  T**4 = cteff*L*(tau + q)/R**2, i.e. Teff**4 = cteff*L/(0.75 R**2);
c  g = cgrav*M/R**2.
c
c  With a q that depends on (Teff, log g), T depends on R and L also
c  through q. The chain rule, at fixed tau, with Teff ~ L**(1/4) R**(-1/2)
c  and g ~ M R**(-2):
c    dtrs = dln T/dln Teff * (-1/2) + dln T/dln g * (-2)
c    dtls = dln T/dln Teff * (1/4)
c  where dln T/dln Teff = (Teff/T) dT/dTeff and dln T/dln g =
c  (1/(T ln 10)) dT/dlog g, both from T_OF_TAU_D. For a q independent of
c  (Teff, log g) this is ASTEC's dtrs = -1/2, dtls = 1/4.
c
c  ars <= 0: ASTEC's interior asks only for q, dq/dtau and d2q/dtau2 (the
c  radiative-gradient factor 1 + dq/dtau and its derivatives). Such a call
c  does not say which star it is for: the (Teff, log g) of the latest call
c  with ars > 0 is used; before any such call, the solar simulation's
c  (5774.501 K, 4.438). tau < 0 is taken as tau = 0, as ASTEC does.
c
c  The mixing length, optional: with the environment variable
c  TRAMPEDACH_ASTEC_ALPHA = f (a positive number), every call with
c  ars > 0 sets ASTEC's alfa (common/mxlcn/, which s/r mixlng reads at
c  each call) to f * ALPHA_INTERP(Teff, log g): f = 1 is the calibration,
c  another f a scale (from a solar calibration, say). Unset, ASTEC's input
c  alfa stands. Inside a Newton iteration alfa follows the iterate's Teff
c  and log g, as q does. The first model outside the grid (IERR = 1: the
c  values of its nearest boundary point) is reported once on unit 6.
c
c  Metallicity: the grid of simulations is [Fe/H] = 0 only (X = 0.7370,
c  Z = 0.0180, Trampedach et al. 2014). The first call with ars > 0 at
c  which the surface [M/H] = log10((z/x)/(0.0180/0.7370)) differs from 0
c  by more than 0.3 dex (or z <= 0) writes one line on unit 6 (reported
c  once; q(tau) and alpha are still the grid's). With TRAMPEDACH_DATA set
c  (another grid file, perhaps of another metallicity) there is no note.
c
c  An error of the library (IERR < 0: no q(tau) table for the grid
c  relation, say), or a TRAMPEDACH_ASTEC_ALPHA that is not a positive
c  number, stops the run with a message on unit 0.
c
      implicit double precision (a-h,o-z)
      common/cqhopf/ d2qhpf
      common /fconst/ pi, ebase, amu, ame, clight, planck, boltzm,
     *  cgrav, amsun, echar, ergev, syear
      common/consts/ av,ah,ahe,az,avda,avd1,ck1,ck2,exh,exhe,exhep,
     .  ct,crho,cpe,che,ca03,caa,ckh,car,ergev1,exhm
      common/mxlcn/ c1,c2,etac,phc,alfa,tprfct,iconcs,imxlng,iturpr
      character*300 msg
      character*64 env
      logical init, outsd, mhdone
      save teffs,gloggs,init,outsd,falfa,mhdone,xlast,zlast
      data teffs,gloggs /5774.501d0,4.438d0/
      data init,outsd,falfa /.false.,.false.,0.d0/
      data mhdone,xlast,zlast /.false.,-1.d0,-1.d0/
c
      if(.not.init) then
        init=.true.
        call get_environment_variable('TRAMPEDACH_ASTEC_ALPHA',env,
     *    length=lenv)
        if(lenv.gt.0) then
          read(env,*,iostat=ios) falfa
          if(ios.ne.0.or..not.(falfa.gt.0)) then
            write(0,'(3a)') ' ttau (trampedach): ',
     *        'TRAMPEDACH_ASTEC_ALPHA must be a positive number, not ',
     *        env(1:max(1,lenv))
            stop 2
          end if
        end if
        call get_environment_variable('TRAMPEDACH_DATA',env,
     *    length=lenv)
        if(lenv.gt.0) mhdone=.true.
      end if
c
      if(tau.le.0) then
        taul=0.d0
c  q is held constant above the top of the tables: tiny tau is tau = 0.
        tauq=1.d-300
      else
        taul=tau
        tauq=tau
      end if
c
      if(ars.gt.0) then
        cteff=0.75/(pi*clight*car)
        teffs=(cteff*als/(0.75d0*ars*ars))**0.25d0
        gloggs=log10(cgrav*ams/(ars*ars))
        if(.not.mhdone.and.(x.ne.xlast.or.z.ne.zlast)) then
          xlast=x
          zlast=z
          if(x.gt.0.and.z.gt.0) then
            amh=log10((z/x)/(0.0180d0/0.7370d0))
          else
            amh=-99.d0
          end if
          if(abs(amh).gt.0.3d0) then
            mhdone=.true.
            write(6,'(a,f6.2,a,f7.4,a,f7.4,a/a)')
     *        ' ttau (trampedach): surface [M/H] =',amh,' (X =',x,
     *        ', Z =',z,') differs by more than 0.3 dex from the'//
     *        ' grid''s [Fe/H] = 0 (X = 0.7370, Z = 0.0180):',
     *        ' ttau (trampedach): q(tau) and alpha are those of'//
     *        ' solar metallicity (reported once)'
          end if
        end if
      end if
c
      call hopf_q2(teffs,gloggs,tauq,qhopf,dqhopf,d2qhpf,ierr)
      if(ierr.lt.0) go to 90
      if(ars.le.0) return
c
      if(falfa.gt.0) then
        call alpha_interp(teffs,gloggs,alpha,ierr)
        if(ierr.lt.0) go to 90
        alfa=falfa*alpha
      end if
      if(ierr.eq.1.and..not.outsd) then
        outsd=.true.
        write(6,'(a,f9.1,a,f7.3,a)') ' ttau (trampedach): Teff =',
     *    teffs,' K, log g =',gloggs,' is outside the grid of '//
     *    'simulations: q(tau) and alpha are its nearest boundary '//
     *    'point''s (reported once)'
      end if
c
      call t_of_tau_d(teffs,gloggs,tauq,t,dtdtau,dtdtef,dtdlgg,ierr)
      if(ierr.lt.0) go to 90
      dlntef=teffs*dtdtef/t
      dlnglg=dtdlgg/(t*log(10.d0))
      dtrs=-0.5d0*dlntef-2*dlnglg
      dtls=0.25d0*dlntef
      dttau=taul*dtdtau/t
      return
c
   90 call ttau_errmsg(msg)
      write(0,'(a,i3,a/a)') ' ttau (trampedach): IERR =', ierr, ':',
     *  msg(1:len_trim(msg))
      stop 2
      end
