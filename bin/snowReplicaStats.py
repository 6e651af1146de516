#!/usr/bin/env python3
# -----------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#     This file is part of snowFoam, an add-on to OpenFOAM; it is free
#     software under the GNU General Public License, version 3 or later.
#
# Module
#     bin/snowReplicaStats.py
#
# Description
#     The statistics of R independent replicas of a run (different seeds),
#     standard library only (used by bin/snowReplicas and the tutorial's
#     summarise.py; docs/physics.md, "Replica intervals"):
#       - replicaEstimate(values, parcelStdErrs): the mean of the R
#         replica deposits, the replica standard error s/sqrt(R) (s the
#         sample standard deviation, R - 1 in its denominator), the
#         Student t_{R-1} interval, and beside it the parcel-statistics
#         standard error of the same mean, sqrt(sum SE_k^2)/R, its normal
#         interval and the variance ratio s^2/mean(SE_k^2) (1 in
#         expectation when the parcel statistics are right);
#       - welch(a, b): the difference b - a of two replica means with
#         Welch's (1947) standard error sqrt(SE_a^2 + SE_b^2), the
#         Welch-Satterthwaite degrees of freedom and the t interval;
#       - tQuantile(p, nu), tCdf(t, nu), normalQuantile(p): Student's t
#         through the regularized incomplete beta function I_x(a, b),
#         evaluated by its continued fraction (A&S 26.5.8, modified Lentz)
#         with the symmetry I_x(a, b) = 1 - I_{1-x}(b, a) (A&S 26.5.2);
#         the quantile by Newton steps on the CDF kept inside a bisection
#         bracket (safe for any nu > 0, integer or not).
#     Tests: tests/cases/replicas/statsTests.py (A&S table 26.10 and closed
#     forms).
# -----------------------------------------------------------------------------

import math


def _betacf(a, b, x):
    """Continued fraction of I_x(a, b) (A&S 26.5.8), modified Lentz."""
    tiny = 1e-300
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab*x/qap
    if abs(d) < tiny:
        d = tiny
    d = 1.0/d
    h = d
    for m in range(1, 10000):
        m2 = 2*m
        aa = m*(b - m)*x/((qam + m2)*(a + m2))
        d = 1.0 + aa*d
        d = tiny if abs(d) < tiny else d
        c = 1.0 + aa/c
        c = tiny if abs(c) < tiny else c
        d = 1.0/d
        h *= d*c
        aa = -(a + m)*(qab + m)*x/((a + m2)*(qap + m2))
        d = 1.0 + aa*d
        d = tiny if abs(d) < tiny else d
        c = 1.0 + aa/c
        c = tiny if abs(c) < tiny else c
        d = 1.0/d
        delta = d*c
        h *= delta
        if abs(delta - 1.0) < 1e-15:
            return h
    raise ArithmeticError('incomplete beta: no convergence (a %g, b %g, x %g)'
                          % (a, b, x))


def betaInc(a, b, x):
    """The regularized incomplete beta function I_x(a, b), a, b > 0."""
    if not (a > 0 and b > 0) or x < 0 or x > 1:
        raise ValueError('betaInc(%g, %g, %g): need a, b > 0, 0 <= x <= 1'
                         % (a, b, x))
    if x == 0 or x == 1:
        return x
    lnFront = (math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
               + a*math.log(x) + b*math.log1p(-x))
    if x < (a + 1)/(a + b + 2):
        return math.exp(lnFront)*_betacf(a, b, x)/a
    return 1.0 - math.exp(lnFront)*_betacf(b, a, 1 - x)/b


def tCdf(t, nu):
    """P(T <= t) for Student's t with nu > 0 degrees of freedom
    (A&S 26.7.1 through 26.5.27: 1 - I_{nu/(nu+t^2)}(nu/2, 1/2)/2)."""
    if not nu > 0:
        raise ValueError('tCdf: degrees of freedom %g, need > 0' % nu)
    if math.isinf(nu):
        return 0.5*math.erfc(-t/math.sqrt(2))
    tail = 0.5*betaInc(0.5*nu, 0.5, nu/(nu + t*t))
    return 1.0 - tail if t >= 0 else tail


def _bisect(f, lo, hi, target):
    """x in [lo, hi] with f(x) = target, f increasing."""
    while f(hi) < target:
        lo, hi = hi, 2*hi
    for _ in range(400):
        mid = 0.5*(lo + hi)
        if f(mid) < target:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12*max(1.0, abs(mid)):
            break
    return 0.5*(lo + hi)


def normalQuantile(p):
    """z with Phi(z) = p, 0 < p < 1 (bisection on erfc)."""
    if not 0 < p < 1:
        raise ValueError('normalQuantile: p = %g, need 0 < p < 1' % p)
    if p < 0.5:
        return -normalQuantile(1 - p)
    return _bisect(lambda z: 0.5*math.erfc(-z/math.sqrt(2)), 0.0, 1.0, p)


def tQuantile(p, nu):
    """t with P(T <= t) = p for Student's t with nu > 0 degrees of freedom
    (nu = inf: the normal quantile)."""
    if not 0 < p < 1:
        raise ValueError('tQuantile: p = %g, need 0 < p < 1' % p)
    if math.isinf(nu):
        return normalQuantile(p)
    if not nu > 0:
        raise ValueError('tQuantile: degrees of freedom %g, need > 0' % nu)
    if p < 0.5:
        return -tQuantile(1 - p, nu)
    # Safeguarded Newton on the CDF (the density is its derivative):
    # a Newton step that leaves the bracket [lo, hi] is a bisection
    lnC = (math.lgamma(0.5*(nu + 1)) - math.lgamma(0.5*nu)
           - 0.5*math.log(nu*math.pi))
    lo, hi = 0.0, 1.0
    while tCdf(hi, nu) < p:
        lo, hi = hi, 2*hi
    t = 0.5*(lo + hi)
    for _ in range(200):
        f = tCdf(t, nu) - p
        if f < 0:
            lo = t
        else:
            hi = t
        pdf = math.exp(lnC - 0.5*(nu + 1)*math.log1p(t*t/nu))
        step = f/pdf if pdf > 0 else math.inf
        tNew = t - step
        if not lo < tNew < hi:
            tNew = 0.5*(lo + hi)
        if abs(tNew - t) <= 1e-13*max(1.0, abs(t)):
            return tNew
        t = tNew
    return t


def mean(xs):
    return math.fsum(xs)/len(xs)


def sampleVariance(xs):
    """s^2 = sum (x - mean)^2/(n - 1), n >= 2."""
    if len(xs) < 2:
        raise ValueError('sample variance of %d value(s): need 2 or more'
                         % len(xs))
    m = mean(xs)
    return math.fsum((x - m)**2 for x in xs)/(len(xs) - 1)


def shiftedEnd(x, q, se, a):
    """The upper end of x with one unseen parcel that moves it by a >= 0:
    x + a + q sqrt(se^2 + a^2) (snowPhysics/snowStatistics.hpp, normal
    branch); the lower end is -shiftedEnd(-x, q, se, a)."""
    return x + a + q*math.sqrt(se*se + a*a)


class ReplicaEstimate(object):
    """The mean of R replica deposits with both intervals.

    largest: w_M [kg], the largest contribution one parcel can make to one
    replica (snowDeposits::largestContribution, the largest of the
    replicas').  One unseen parcel of w_M in any of the R runs moves their
    mean by a = w_M/R, so both upper ends take it as the single run's does
    (snowPhysics/snowStatistics.hpp, normal branch): high = (mean + a) +
    q sqrt(SE^2 + a^2), q = t_{R-1} (replica) or z (parcel statistics);
    tailDominated: a exceeds the half-width q SE of the interval (one
    unseen heavy parcel would move the mean by more than its interval
    says).  Without it (None) the upper ends are mean + q SE."""

    def __init__(self, values, parcelStdErrs=None, confidence=0.95,
                 largest=None):
        R = len(values)
        if R < 2:
            raise ValueError('replicas: %d, need at least 2 (the scatter of'
                             ' one run is not known)' % R)
        if not 0 < confidence < 1:
            raise ValueError('confidence %g, need 0 < c < 1' % confidence)
        self.R = R
        self.confidence = confidence
        self.values = list(values)
        self.mean = mean(values)
        self.sd = math.sqrt(sampleVariance(values))     # s, one replica
        self.stdErr = self.sd/math.sqrt(R)              # of the mean
        self.dof = R - 1
        self.t = tQuantile(0.5 + 0.5*confidence, self.dof)
        if largest is not None and not largest >= 0:
            raise ValueError('largest contribution %r, need >= 0' % largest)
        self.largest = largest
        a = largest/R if largest is not None else 0.0
        self.tailShift = a

        self.low = self.mean - self.t*self.stdErr
        self.high = shiftedEnd(self.mean, self.t, self.stdErr, a)
        self.tailDominated = a > self.t*self.stdErr
        self.parcelStdErr = None
        self.varianceRatio = None
        if parcelStdErrs is not None:
            if len(parcelStdErrs) != R:
                raise ValueError('%d standard errors for %d replicas'
                                 % (len(parcelStdErrs), R))
            # The mean of R independent runs: Var = sum Var_k/R^2
            ms2 = math.fsum(se*se for se in parcelStdErrs)/R
            self.parcelStdErr = math.sqrt(ms2/R)
            z = normalQuantile(0.5 + 0.5*confidence)
            self.parcelLow = self.mean - z*self.parcelStdErr
            self.parcelHigh = shiftedEnd(self.mean, z, self.parcelStdErr, a)
            self.tailDominated = (self.tailDominated
                                  or a > z*self.parcelStdErr)
            # s^2 over the mean parcel variance: ratio ~ chi^2_{R-1}
            # when the parcel statistics are right (and S^2 not noisy)
            self.varianceRatio = (self.sd**2/ms2 if ms2 > 0
                                  else (0.0 if self.sd == 0 else math.inf))

    def widthRatio(self):
        """Replica interval half-width over the parcel one."""
        if not self.parcelStdErr:
            return math.inf if self.stdErr > 0 else 1.0
        return self.t*self.stdErr/(normalQuantile(0.5 + 0.5*self.confidence)
                                   * self.parcelStdErr)


def welch(a, b, confidence=0.95):
    """The difference b.mean - a.mean of two independent replica means
    (ReplicaEstimate or (mean, stdErr, dof) tuples): dict with diff,
    stdErr = sqrt(SE_a^2 + SE_b^2), the Welch-Satterthwaite degrees of
    freedom nu = SE^4/(SE_a^4/dof_a + SE_b^4/dof_b) (Welch 1947,
    Biometrika 34:28; Satterthwaite 1946), t = t_{nu, (1+c)/2}, the
    interval diff -+ t SE, the two-sided p value 2 P(T_nu > |diff|/SE) and
    significant (the interval excludes 0)."""
    def parts(x):
        if isinstance(x, ReplicaEstimate):
            return x.mean, x.stdErr, x.dof
        return x
    ma, sa, na = parts(a)
    mb, sb, nb = parts(b)
    d = mb - ma
    se = math.hypot(sa, sb)
    if se == 0:
        nu = float(na + nb)
        return dict(diff=d, stdErr=0.0, dof=nu, t=tQuantile(
            0.5 + 0.5*confidence, nu), low=d, high=d,
            p=(1.0 if d == 0 else 0.0), significant=(d != 0))
    den = (sa**4/na if sa > 0 else 0.0) + (sb**4/nb if sb > 0 else 0.0)
    nu = se**4/den
    t = tQuantile(0.5 + 0.5*confidence, nu)
    p = 2*(1 - tCdf(abs(d)/se, nu))
    return dict(diff=d, stdErr=se, dof=nu, t=t, low=d - t*se,
                high=d + t*se, p=p, significant=abs(d) > t*se)


def withTail(res, shiftLow, shiftHigh):
    """A difference d = b - a (the dict of welch or paired) with one unseen
    parcel of the largest possible contribution in either run: it moves d
    by +shiftHigh (in b: w_M,b/R_b) or -shiftLow (in a: w_M,a/R_a), so
    high = d + shiftHigh + t sqrt(SE^2 + shiftHigh^2) and low likewise
    (snowStatistics.hpp's normal branch); significant: the widened interval
    excludes 0 (the p value stays that of the t statistic alone);
    tailDominated: a shift exceeds t SE.  Returns a new dict."""
    for x in (shiftLow, shiftHigh):
        if not x >= 0:
            raise ValueError('tail shift %r, need >= 0' % x)
    r = dict(res)
    t, se, d = res['t'], res['stdErr'], res['diff']
    r['low'] = -shiftedEnd(-d, t, se, shiftLow)
    r['high'] = shiftedEnd(d, t, se, shiftHigh)
    r['significant'] = r['low'] > 0 or r['high'] < 0
    r['tailDominated'] = max(shiftLow, shiftHigh) > t*se
    return r


def paired(a, b, confidence=0.95):
    """The difference b - a of two replica sets run with the same seeds
    (common random numbers: replica k of a and of b share their random
    streams): d_k = b_k - a_k, its mean, stdErr = s_d/sqrt(R), the
    t_{R-1} interval, the two-sided p value and significant; and gain, the
    variance of the difference had the runs been independent,
    (s_a^2 + s_b^2)/R, over the paired one, s_d^2/R (> 1: the pairing
    helps; the seeds' scatter of both, Law & Kelton 2000, sect. 11.2)."""
    if len(a) != len(b):
        raise ValueError('paired: %d and %d replicas' % (len(a), len(b)))
    R = len(a)
    if R < 2:
        raise ValueError('paired: %d replicas, need at least 2' % R)
    d = [y - x for x, y in zip(a, b)]
    md = mean(d)
    sd2 = sampleVariance(d)
    se = math.sqrt(sd2/R)
    nu = R - 1
    t = tQuantile(0.5 + 0.5*confidence, nu)
    indep = sampleVariance(a) + sampleVariance(b)
    gain = indep/sd2 if sd2 > 0 else (math.inf if indep > 0 else 1.0)
    if se == 0:
        p = 1.0 if md == 0 else 0.0
    else:
        p = 2*(1 - tCdf(abs(md)/se, nu))
    return dict(diff=md, stdErr=se, dof=nu, t=t, low=md - t*se,
                high=md + t*se, p=p, significant=abs(md) > t*se, gain=gain)
