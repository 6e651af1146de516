/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | snowFoam: snow deposition on vehicles
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 snowFoam developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of snowFoam, an add-on to OpenFOAM.

    snowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    snowFoam is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with snowFoam.  If not, see <http://www.gnu.org/licenses/>.

Namespace
    snowPhysics::statistics

Description
    Statistical uncertainty of a Monte-Carlo deposit.

    A deposit (the snow mass on a face, a patch or a sensor) is the sum
    M = sum_i x_i of independent parcel contributions x_i = nParticle_i m_i
    [kg] (the parcel's physical mass, importance weights included).  Under
    the independent-parcel (compound-Poisson) assumption the variance of M
    is estimated by S2 = sum_i x_i^2 [kg2].  Everything here works from the
    three running sums (n, M, S2) of DepositSums, which reduce in parallel
    and across restarts by plain addition.

    - standard error SE = sqrt(S2), effective parcel count nEff = M^2/S2
      (the number of equal-mass parcels with the same relative error);
    - a two-sided confidence interval for the expected deposit E[M]:
      normal M -/+ z SE for nEff >= nEffNormal (default 1000); below that a
      gamma (scaled-Poisson, Garwood) interval: M/s with s = S2/M is treated
      as a Poisson count of nEff parcels of mass s,
          lower = s G^-1(alpha/2; nEff),
      and the upper end, as in Fay & Feuer (1997), is the same construction
      with one more parcel of mass w = max(x_max, w_M) added, x_max the
      largest observed contribution and w_M the largest contribution one
      parcel could make, given by the caller (M' = M + w, S2' = S2 + w^2,
      s' = S2'/M', nEff' = M'^2/S2'):
          upper = s' G^-1(1 - alpha/2; nEff')
      and in the normal branch likewise upper = M' + z sqrt(S2'): the
      largest possible contribution is in the upper end at every nEff, so
      that a rare heavy parcel that no run saw still counts
      (G^-1(p; a): quantile of the unit-scale gamma distribution of shape
      a, i.e. chi2_p(2a)/2).  With equal parcel masses both ends are the
      exact Garwood (1936) interval;
    - for an empty deposit the same construction gives the two-sided
      interval [0, -ln(alpha/2) m] and the one-sided upper bound
      -ln(1 - conf) m (2.996 m at 95 %: with probability conf the expected
      parcel count is below it);
    - the difference of two independent deposits with a normal interval and
      a significance flag.

    Coverage (the fraction of repeated runs whose interval contains the
    expected deposit), measured by simulation in
    tests/unit/snowPhysics/statisticsTests.cpp: at or above nominal within
    the simulation's scatter for equal parcel masses at any nEff, and for
    lognormally spread masses with log-sd 0.5 (coefficient of variation
    0.53); with log-sd 1 (CV 1.3) only from nEff ~ 10 on: widely spread
    parcel masses make S2 itself uncertain at small counts (table in
    docs/physics.md).  Keep importance weights bounded (defensive mixtures).

    The justification and the assumptions (what breaks independence) are in
    docs/physics.md, "Statistical uncertainty of deposits".  Not for the
    impact hot path (output time only); plain C++11, no OpenFOAM types.

    References
        M. Abramowitz, I.A. Stegun, Handbook of Mathematical Functions,
        1964: 6.5 (incomplete gamma), 26.2.23 (normal quantile start),
        26.4 and table 26.8 (chi-square percentage points).
        F. Garwood, Biometrika 28 (1936) 437-442 (Poisson interval).
        M.P. Fay, E.J. Feuer, Stat. Med. 16 (1997) 791-801 (gamma intervals
        for weighted sums of Poisson variables).

SourceFiles
    snowStatistics.cpp

\*---------------------------------------------------------------------------*/

#ifndef snowStatistics_hpp
#define snowStatistics_hpp

namespace snowPhysics
{
namespace statistics
{

// * * * * * * * * * * * * * * * Special functions  * * * * * * * * * * * * //

//- Standard normal cumulative distribution Phi(x)
double normalCdf(double x);

//- Standard normal quantile: the x with Phi(x) = p, 0 < p < 1 (A&S 26.2.23
//  start, Newton steps on erfc to full double precision).  Throws
//  InputError("p") outside (0, 1).
double normalQuantile(double p);

//- Regularized lower incomplete gamma function P(a, x) (A&S 6.5.1),
//  a > 0, x >= 0: series for x < a + 1, continued fraction of Q otherwise
double gammaP(double a, double x);

//- Regularized upper incomplete gamma function Q(a, x) = 1 - P(a, x),
//  computed directly (no cancellation in the upper tail)
double gammaQ(double a, double x);

//- Quantile of the unit-scale gamma distribution of shape a > 0: the x
//  with P(a, x) = p, 0 < p < 1.  Safeguarded Newton (bisection fallback
//  in a bracket), relative accuracy ~1e-12.  Throws InputError naming "p"
//  or "a".
double gammaQuantile(double p, double a);

//- Chi-square cumulative distribution with k > 0 degrees of freedom
double chiSquareCdf(double x, double k);

//- Chi-square quantile chi2_p(k) = 2 gammaQuantile(p, k/2)
double chiSquareQuantile(double p, double k);


// * * * * * * * * * * * * * * * * Deposit sums  * * * * * * * * * * * * * * //

//- The running sums of one deposit.  Reduce in parallel (and over restarts)
//  by adding member by member: operator+=.
struct DepositSums
{
    //- Number of parcel contributions (stuck parcels) [-]
    double n = 0;

    //- M = sum of the parcel masses x_i = nParticle m [kg]
    double sum_kg = 0;

    //- S2 = sum of x_i^2 [kg2]
    double sumSqr_kg2 = 0;

    //- Largest single contribution x_max [kg] (reduces with max, not sum)
    double max_kg = 0;

    //- Add one parcel contribution x_kg >= 0
    void add(double x_kg);

    //- Add another deposit's sums (parallel reduction, restart): n, sum_kg
    //  and sumSqr_kg2 add, max_kg is the larger of the two
    DepositSums& operator+=(const DepositSums& other);
};


// * * * * * * * * * * * * * * * * Estimators  * * * * * * * * * * * * * * * //

//- Standard error sqrt(S2) [kg] of a deposit with sum of squares S2 [kg2]
double standardError(double sumSqr_kg2);

//- Effective parcel count nEff = M^2/S2; 0 for an empty deposit (S2 = 0)
double effectiveCount(double sum_kg, double sumSqr_kg2);

//- How an interval was obtained
enum class IntervalMethod
{
    normal,           //!< M -/+ z SE (nEff >= nEffNormal)
    scaledPoisson,    //!< gamma (scaled Poisson) interval
    zeroCount         //!< no contribution: [0, -ln(alpha/2) parcelMass]
};

//- Name of a method ("normal", "scaledPoisson", "zeroCount")
const char* intervalMethodName(IntervalMethod m);

//- A confidence interval [kg]
struct Interval
{
    double lower_kg = 0;
    double upper_kg = 0;
    IntervalMethod method = IntervalMethod::zeroCount;
};

//- Two-sided interval for the expected deposit at the given confidence
//  (0 < confidence < 1): normal if nEff >= nEffNormal (>= 1), else the
//  gamma interval of the Description; parcelMass_kg > 0 is w_M, the
//  largest contribution one parcel could make (the multi-shot factor
//  times the largest parcel mass with its importance weights), used as
//  the floor of the added parcel's mass and for an empty deposit.  Throws InputError naming
//  "n", "sum_kg", "sumSqr_kg2", "max_kg", "parcelMass_kg", "confidence" or
//  "nEffNormal" (also for inconsistent sums, e.g. S2 > M^2).
Interval confidenceInterval
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence = 0.95,
    double nEffNormal = 1000
);

//- One-sided upper bound [kg] on the expected deposit at the given
//  confidence: M + z_conf SE if nEff >= nEffNormal, else the gamma upper
//  end with probability conf (for an empty deposit zeroCountUpperBound).
//  Same arguments and checks as confidenceInterval.
double upperBound
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence = 0.95,
    double nEffNormal = 1000
);

//- One-sided upper bound [kg] on the expected deposit when no parcel
//  contributed: -ln(1 - confidence) parcels (2.996 at 0.95) of the
//  representative mass parcelMass_kg > 0.  Throws InputError naming
//  "parcelMass_kg" or "confidence".
double zeroCountUpperBound(double parcelMass_kg, double confidence = 0.95);

//- Everything a report needs about one deposit
struct Estimate
{
    double n = 0;                  //!< contributing parcels [-]
    double mass_kg = 0;            //!< M [kg]
    double standardError_kg = 0;   //!< sqrt(S2) [kg]
    double nEff = 0;               //!< M^2/S2 [-]
    Interval interval;             //!< two-sided confidence interval

    //- One-sided upper bound at the same confidence [kg]; for an empty
    //  deposit the figure to report instead of a bare 0
    double upperBound_kg = 0;

    //- The largest contribution one parcel could make, w = max(x_max,
    //  w_M) [kg]: the added parcel of the upper end
    double largest_kg = 0;

    //- One unseen parcel of largest_kg would exceed the statistical
    //  half-width z SE: the estimate rests on parcels not seen (always
    //  true for an empty deposit)
    bool tailDominated = true;

    //- Half the interval width relative to M (inf for an empty deposit)
    double relativeHalfWidth() const;
};

//- All of the above for one deposit (arguments as confidenceInterval)
Estimate estimate
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence = 0.95,
    double nEffNormal = 1000
);

//- Difference of two independent deposits A - B
struct Difference
{
    double difference_kg = 0;      //!< M_A - M_B [kg]
    double standardError_kg = 0;   //!< sqrt(S2_A + S2_B) [kg]
    double lower_kg = 0;           //!< difference -/+ z SE
    double upper_kg = 0;
    bool significant = false;      //!< the interval excludes 0
};

//- Difference A - B of two independent deposits (e.g. deposit physics on
//  and off, frozen and transient flow) with a two-sided normal interval at
//  the given confidence; significant if the interval excludes zero.
//  The normal approximation wants nEff of about 10 or more on each side;
//  an empty deposit contributes no variance, so a difference against an
//  empty deposit is only as good as the other side's error.
Difference difference
(
    const DepositSums& a,
    const DepositSums& b,
    double confidence = 0.95
);


// ************************************************************************* //

} // End namespace statistics
} // End namespace snowPhysics

#endif

// ************************************************************************* //
