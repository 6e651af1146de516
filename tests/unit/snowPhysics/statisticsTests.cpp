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

Description
    Tests of snowStatistics: the special functions against tabulated values
    (Abramowitz & Stegun 1964, table 26.1 normal quantiles and table 26.8
    chi-square percentage points, 6 significant figures) and closed forms;
    the deposit estimators; and the coverage of the confidence intervals
    by simulation (compound Poisson with fixed and lognormal parcel masses,
    expected nEff from 1 to 1000).

\*---------------------------------------------------------------------------*/

#include "snowStatistics.hpp"
#include "snowPhysics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace snowPhysics::statistics;
using snowPhysics::InputError;

namespace
{

//- Relative difference
double rel(double a, double b)
{
    return std::abs(a - b)/std::abs(b);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Special functions  * * * * * * * * * * * * * //

// A&S table 26.1 / standard values of the normal quantile
TEST(NormalQuantile, TabulatedValues)
{
    EXPECT_NEAR(normalQuantile(0.975), 1.959963985, 1e-9);
    EXPECT_NEAR(normalQuantile(0.95), 1.644853627, 1e-9);
    EXPECT_NEAR(normalQuantile(0.995), 2.575829304, 1e-9);
    EXPECT_NEAR(normalQuantile(0.999), 3.090232306, 1e-9);
    EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-15);
    EXPECT_NEAR(normalQuantile(0.025), -1.959963985, 1e-9);
}

TEST(NormalQuantile, RoundTripIncludingFarTails)
{
    for (double p : {1e-300, 1e-100, 1e-12, 1e-5, 0.01, 0.3, 0.5, 0.7,
                     0.99, 1 - 1e-9})
    {
        const double x = normalQuantile(p);
        if (p < 0.5)
        {
            EXPECT_LT(rel(normalCdf(x), p), 1e-12) << "p = " << p;
        }
        else
        {
            EXPECT_LT(rel(normalCdf(-x), 1 - p), 1e-7) << "p = " << p;
        }
    }
    EXPECT_THROW(normalQuantile(0), InputError);
    EXPECT_THROW(normalQuantile(1), InputError);
    EXPECT_THROW(normalQuantile(std::nan("")), InputError);
}

// Closed forms of the regularized incomplete gamma function (A&S 6.5)
TEST(IncompleteGamma, ClosedForms)
{
    for (double x : {1e-8, 0.01, 0.3, 1.0, 2.5, 7.0, 30.0, 200.0})
    {
        // a = 1: exponential
        EXPECT_NEAR(gammaP(1, x), -std::expm1(-x), 1e-14) << x;
        EXPECT_LT(rel(gammaQ(1, x), std::exp(-x)), 1e-12) << x;
        // a = 1/2: erf(sqrt x) (A&S 6.5.17)
        EXPECT_NEAR(gammaP(0.5, x), std::erf(std::sqrt(x)), 1e-14) << x;
        // integer a: Q(n, x) is the Poisson probability of fewer than n
        // events (A&S 6.5.13 / 26.4.21)
        for (int n : {2, 5, 17})
        {
            double sum = 0, term = std::exp(-x);
            for (int k = 0; k < n; ++k)
            {
                sum += term;
                term *= x/(k + 1);
            }
            EXPECT_LT(std::abs(gammaQ(n, x) - sum), 1e-13 + 1e-11*sum)
                << "n = " << n << " x = " << x;
        }
    }
    EXPECT_EQ(gammaP(3, 0), 0);
    EXPECT_EQ(gammaQ(3, 0), 1);
    EXPECT_THROW(gammaP(0, 1), InputError);
    EXPECT_THROW(gammaP(1, -1), InputError);
}

// Abramowitz & Stegun, table 26.8 (percentage points of the chi-square
// distribution, listed there by the upper tail Q = 1 - P), 6 significant
// figures: chi2_P(nu) with P the lower-tail probability
TEST(ChiSquareQuantile, AbramowitzStegunTable26_8)
{
    struct Row { double P, nu, chi2; };
    const Row table[] =
    {
        {0.005, 1, 3.92704e-5}, {0.025, 1, 9.82069e-4},
        {0.05, 1, 3.93214e-3}, {0.95, 1, 3.84146}, {0.975, 1, 5.02389},
        {0.995, 1, 7.87944},
        {0.005, 2, 0.0100251}, {0.025, 2, 0.0506356}, {0.05, 2, 0.102587},
        {0.95, 2, 5.99146}, {0.975, 2, 7.37776}, {0.995, 2, 10.5966},
        {0.025, 3, 0.215795}, {0.95, 3, 7.81473}, {0.975, 3, 9.34840},
        {0.025, 4, 0.484419}, {0.95, 4, 9.48773}, {0.975, 4, 11.1433},
        {0.005, 10, 2.15585}, {0.025, 10, 3.24697}, {0.05, 10, 3.94030},
        {0.95, 10, 18.3070}, {0.975, 10, 20.4832}, {0.995, 10, 25.1882},
        {0.05, 20, 10.8508}, {0.95, 20, 31.4104},
        {0.005, 30, 13.7867}, {0.05, 30, 18.4927}, {0.95, 30, 43.7730},
        {0.995, 30, 53.6720},
        {0.005, 100, 67.3276}, {0.05, 100, 77.9295}, {0.5, 100, 99.3341},
        {0.95, 100, 124.342}, {0.995, 100, 140.169}
    };
    for (const Row& r : table)
    {
        EXPECT_LT(rel(chiSquareQuantile(r.P, r.nu), r.chi2), 1e-5)
            << "chi2_" << r.P << "(" << r.nu << ") = "
            << chiSquareQuantile(r.P, r.nu) << ", table " << r.chi2;
    }
    // nu = 2 in closed form: chi2_P(2) = -2 ln(1 - P)
    for (double P : {1e-6, 0.025, 0.5, 0.975, 1 - 1e-8})
    {
        EXPECT_LT(rel(chiSquareQuantile(P, 2), -2*std::log1p(-P)), 1e-11)
            << P;
    }
    // nu = 1: chi2_P(1) = z_{(1+P)/2}^2
    EXPECT_LT(rel(chiSquareQuantile(0.9, 1),
                  std::pow(normalQuantile(0.95), 2)), 1e-11);
}

TEST(GammaQuantile, RoundTripOverShapesAndTails)
{
    for (double a : {0.05, 0.5, 1.0, 3.7, 10.0, 101.0, 1000.0, 1e5})
    {
        for (double p : {1e-10, 1e-3, 0.025, 0.5, 0.975, 1 - 1e-10})
        {
            const double x = gammaQuantile(p, a);
            ASSERT_TRUE(std::isfinite(x) && x > 0) << a << " " << p;
            if (p <= 0.5)
            {
                EXPECT_LT(rel(gammaP(a, x), p), 1e-9)
                    << "a = " << a << " p = " << p;
            }
            else
            {
                EXPECT_LT(rel(gammaQ(a, x), 1 - p), 1e-6)
                    << "a = " << a << " p = " << p;
            }
        }
    }
    EXPECT_THROW(gammaQuantile(0.5, 0), InputError);
    EXPECT_THROW(gammaQuantile(1.5, 1), InputError);
}


// * * * * * * * * * * * * * * * * Estimators  * * * * * * * * * * * * * * * //

TEST(DepositSums, AddAndReduce)
{
    DepositSums a, b;
    a.add(1.0); a.add(2.0);
    b.add(3.0);
    DepositSums all = a;
    all += b;
    EXPECT_EQ(all.n, 3);
    EXPECT_DOUBLE_EQ(all.sum_kg, 6.0);
    EXPECT_DOUBLE_EQ(all.sumSqr_kg2, 14.0);
    EXPECT_DOUBLE_EQ(all.max_kg, 3.0);
    EXPECT_DOUBLE_EQ(standardError(all.sumSqr_kg2), std::sqrt(14.0));
    EXPECT_DOUBLE_EQ(effectiveCount(all.sum_kg, all.sumSqr_kg2), 36.0/14);
    EXPECT_EQ(effectiveCount(0, 0), 0);
    EXPECT_THROW(a.add(-1e-9), InputError);
}

// Equal parcel masses: nEff = n and the small-count interval is exactly
// Garwood's; published values for n = 1, 5, 10 at 95 % (e.g. Garwood 1936;
// the chi-square table above): (0.0253, 5.572), (1.6235, 11.668),
// (4.7954, 18.390)
TEST(ConfidenceInterval, EqualMassesGiveGarwood)
{
    const double m = 2.5e-9;
    const double garwood[][3] =
        {{1, 0.0253178, 5.57164}, {5, 1.62348, 11.6683},
         {10, 4.79539, 18.3904}};
    for (const auto& g : garwood)
    {
        DepositSums s;
        for (int i = 0; i < g[0]; ++i) s.add(m);
        const Estimate e = estimate(s, m);
        EXPECT_NEAR(e.nEff, g[0], 1e-9);
        EXPECT_EQ(e.interval.method, IntervalMethod::scaledPoisson);
        EXPECT_LT(rel(e.interval.lower_kg, g[1]*m), 2e-5) << g[0];
        EXPECT_LT(rel(e.interval.upper_kg, g[2]*m), 2e-5) << g[0];
    }
}

TEST(ConfidenceInterval, NormalForLargeNEff)
{
    // 2000 equal parcels: nEff = 2000 >= 1000, lower M - 1.96 sqrt(S2);
    // the upper end has the added parcel of mass w = 1e-6 (the largest
    // possible) at every nEff: M + w + 1.96 sqrt(S2 + w^2)
    DepositSums s;
    for (int i = 0; i < 2000; ++i) s.add(1e-6);
    const Interval ci = confidenceInterval(s, 1e-6);
    EXPECT_EQ(ci.method, IntervalMethod::normal);
    const double M = 2000e-6, se = std::sqrt(2000.0)*1e-6;
    const double w = 1e-6, seW = std::sqrt(2001.0)*1e-6;
    EXPECT_LT(rel(ci.lower_kg, M - 1.959963985*se), 1e-9);
    EXPECT_LT(rel(ci.upper_kg, M + w + 1.959963985*seW), 1e-9);
    EXPECT_LT(rel(upperBound(s, 1e-6),
                  M + w + 1.644853627*seW), 1e-9);
    // A heavier possible parcel (w_M = 1e-4, never seen) widens the upper
    // end by itself and its variance: M + w_M + 1.96 sqrt(S2 + w_M^2)
    const double wM = 1e-4;
    EXPECT_LT
    (
        rel(confidenceInterval(s, wM).upper_kg,
            M + wM + 1.959963985*std::sqrt(se*se + wM*wM)),
        1e-9
    );
    EXPECT_NEAR(estimate(s, wM).largest_kg, wM, 1e-20);
    // ... and is flagged: one such parcel exceeds 1.96 SE = 8.8e-5
    EXPECT_TRUE(estimate(s, wM).tailDominated);
    EXPECT_FALSE(estimate(s, 1e-6).tailDominated);
    // The threshold is configurable, and the two methods agree within
    // 0.5 % at nEff = 2000
    const Interval cp =
        confidenceInterval(s, 1e-6, 0.95, 1e9);
    EXPECT_EQ(cp.method, IntervalMethod::scaledPoisson);
    EXPECT_LT(rel(cp.lower_kg, ci.lower_kg), 0.005);
    EXPECT_LT(rel(cp.upper_kg, ci.upper_kg), 0.005);
    // 99 % is wider than 95 %
    const Interval c99 =
        confidenceInterval(s, 1e-6, 0.99);
    EXPECT_LT(c99.lower_kg, ci.lower_kg);
    EXPECT_GT(c99.upper_kg, ci.upper_kg);
}

TEST(ConfidenceInterval, BadInput)
{
    auto sums = [](double n, double M, double S2, double mx)
    {
        DepositSums d;
        d.n = n; d.sum_kg = M; d.sumSqr_kg2 = S2; d.max_kg = mx;
        return d;
    };
    const DepositSums good = sums(2, 1, 0.5, 0.7);
    EXPECT_NO_THROW(confidenceInterval(good, 0.5));
    EXPECT_THROW(confidenceInterval(sums(2, 1, 0, 0.7), 0.5), InputError);
    EXPECT_THROW(confidenceInterval(sums(2, 1, 2, 1), 0.5), InputError);
    EXPECT_THROW(confidenceInterval(sums(2, 1, 0.5, 0.4), 0.5), InputError);
    EXPECT_THROW(confidenceInterval(sums(2, 1, 0.5, 1.5), 0.5), InputError);
    EXPECT_THROW(confidenceInterval(sums(-1, 1, 0.5, 0.7), 0.5), InputError);
    EXPECT_THROW(confidenceInterval(good, 0), InputError);
    EXPECT_THROW(confidenceInterval(good, 0.5, 1.0), InputError);
    EXPECT_THROW(confidenceInterval(good, 0.5, 0.95, 0.5), InputError);
    try
    {
        confidenceInterval(good, 0.5, 95);
        FAIL() << "confidence 95 accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), "confidence");
        EXPECT_NE(std::string(e.what()).find("(0, 1)"), std::string::npos);
    }
    try
    {
        confidenceInterval(sums(2, 1, 2, 1), 0.5);
        FAIL() << "S2 > M^2 accepted";
    }
    catch (const InputError& e)
    {
        EXPECT_EQ(e.parameter(), "sumSqr_kg2");
    }
}

// Unequal masses: the upper end adds one parcel of mass max(x_max, m)
// (Fay & Feuer 1997), which for equal masses is Garwood's nEff + 1
TEST(ConfidenceInterval, UnequalMassesUpperEnd)
{
    DepositSums s;
    s.add(1.0); s.add(1.0); s.add(4.0);
    const Interval ci = confidenceInterval(s, 1.0);
    const double sc = 18.0/6.0, nEff = 36.0/18.0;
    EXPECT_NEAR(ci.lower_kg, sc*gammaQuantile(0.025, nEff), 1e-12);
    // x_max = 4 > m = 1: one more parcel of 4
    EXPECT_NEAR(ci.upper_kg, 34.0/10*gammaQuantile(0.975, 100.0/34), 1e-12);
    // m = 5 > x_max: one more parcel of 5
    EXPECT_NEAR(confidenceInterval(s, 5.0).upper_kg,
                43.0/11*gammaQuantile(0.975, 121.0/43), 1e-12);
    // One-sided bound: below the two-sided upper end, above M
    const double ub = upperBound(s, 1.0);
    EXPECT_NEAR(ub, 34.0/10*gammaQuantile(0.95, 100.0/34), 1e-12);
    EXPECT_LT(ub, ci.upper_kg);
    EXPECT_GT(ub, s.sum_kg);
}

// No stuck parcel: P(N = 0) = exp(-lambda), so lambda < -ln(1 - conf)
// with probability conf (one-sided), and lambda < -ln(alpha/2) is the
// two-sided Garwood upper end
TEST(ZeroCount, UpperBound)
{
    EXPECT_NEAR(zeroCountUpperBound(1.0), 2.995732274, 1e-9);
    EXPECT_NEAR(zeroCountUpperBound(2e-9, 0.9), 2e-9*std::log(10.0), 1e-20);
    const Estimate e = estimate(DepositSums(), 3e-9);
    EXPECT_EQ(e.interval.method, IntervalMethod::zeroCount);
    EXPECT_EQ(e.interval.lower_kg, 0);
    EXPECT_NEAR(e.upperBound_kg, 2.995732274*3e-9, 1e-17);
    EXPECT_NEAR(e.interval.upper_kg, 3.688879454*3e-9, 1e-17);
    EXPECT_TRUE(std::isinf(e.relativeHalfWidth()));
    EXPECT_THROW(estimate(DepositSums(), 0), InputError);
    EXPECT_THROW(zeroCountUpperBound(1, 0), InputError);
    // The empty deposit is the limit of the gamma construction
    EXPECT_NEAR(upperBound(DepositSums(), 1.0), zeroCountUpperBound(1.0),
                1e-9);
}

TEST(Difference, IntervalAndSignificance)
{
    DepositSums a, b;
    for (int i = 0; i < 100; ++i) a.add(1.0);
    for (int i = 0; i < 50; ++i) b.add(1.0);
    const Difference d = difference(a, b);
    EXPECT_DOUBLE_EQ(d.difference_kg, 50);
    EXPECT_DOUBLE_EQ(d.standardError_kg, std::sqrt(150.0));
    EXPECT_NEAR(d.lower_kg, 50 - 1.959963985*std::sqrt(150.0), 1e-8);
    EXPECT_TRUE(d.significant);         // 50 > 1.96 x 12.2
    const Difference dr = difference(b, a);
    EXPECT_TRUE(dr.significant);
    EXPECT_LT(dr.upper_kg, 0);

    DepositSums c;
    for (int i = 0; i < 90; ++i) c.add(1.0);
    EXPECT_FALSE(difference(a, c).significant);   // 10 < 1.96 x 13.8
    EXPECT_FALSE(difference(DepositSums(), DepositSums()).significant);
}


// * * * * * * * * * * * * * Coverage by simulation * * * * * * * * * * * * //

namespace
{

//- Outcome of R repeated compound-Poisson deposits
struct Coverage
{
    int covered = 0, tooHigh = 0, tooLow = 0, boundBelow = 0, R = 0;
    double fraction() const { return double(covered)/R; }
};

//- R deposits of N ~ Poisson(lambda) parcels, masses 1 (sigma = 0) or
//  lognormal of mean 1 and log-standard-deviation sigma; true expected
//  deposit lambda.  The empty-deposit bound uses the mean parcel mass 1.
Coverage simulate
(
    std::mt19937_64& gen, double lambda, double sigma, int R,
    double confidence
)
{
    std::poisson_distribution<long> count(lambda);
    std::lognormal_distribution<double> mass(-0.5*sigma*sigma, sigma);
    Coverage c;
    c.R = R;
    for (int r = 0; r < R; ++r)
    {
        DepositSums s;
        const long n = count(gen);
        for (long i = 0; i < n; ++i)
        {
            s.add(sigma > 0 ? mass(gen) : 1.0);
        }
        const Estimate e = estimate(s, 1.0, confidence);
        if (lambda < e.interval.lower_kg) ++c.tooHigh;
        else if (lambda > e.interval.upper_kg) ++c.tooLow;
        else ++c.covered;
        if (lambda > e.upperBound_kg) ++c.boundBelow;
    }
    return c;
}

//- Coverage table over expected nEff from 1 to 1000; the interval must
//  cover at least nominal - 3 binomial sd from nEff = minNEff on, and at
//  least floorCoverage below it
void coverageTable
(
    double sigma, double confidence, double minNEff,
    double floorCoverage = 0
)
{
    // Expected nEff = lambda E[x]^2/E[x^2] = lambda exp(-sigma^2)
    const double nEffs[] = {1, 3, 10, 30, 100, 300, 1000};
    std::mt19937_64 gen(20260501);
    const int R = 4000;
    const double sd = std::sqrt(confidence*(1 - confidence)/R);
    std::printf
    (
        "  masses %s (log-sd %g), confidence %.2f, %d repetitions, "
        "binomial sd %.4f\n"
        "    nEff   lambda  coverage  tooHigh  tooLow   one-sided bound "
        "below\n",
        sigma > 0 ? "lognormal" : "equal", sigma, confidence, R, sd
    );
    for (double nEff : nEffs)
    {
        const double lambda = nEff*std::exp(sigma*sigma);
        const Coverage c = simulate(gen, lambda, sigma, R, confidence);
        std::printf
        (
            "    %5g  %7.1f  %.4f    %.4f   %.4f   %.4f\n", nEff, lambda,
            c.fraction(), double(c.tooHigh)/R, double(c.tooLow)/R,
            double(c.boundBelow)/R
        );
        if (nEff < minNEff)
        {
            EXPECT_GT(c.fraction(), floorCoverage)
                << "nEff " << nEff << " sigma " << sigma;
            continue;
        }
        // Not below nominal beyond the simulation's 3-sigma scatter
        EXPECT_GT(c.fraction(), confidence - 3*sd)
            << "nEff " << nEff << " sigma " << sigma;
        // The one-sided bound fails in at most 1 - confidence of the runs
        EXPECT_LT(double(c.boundBelow)/R, 1 - confidence + 3*sd)
            << "nEff " << nEff << " sigma " << sigma;
        // Not grossly conservative either: a Poisson count's discreteness
        // makes exact intervals conservative at small counts (Garwood at
        // lambda = 1: 0.98); from nEff = 30 on within 3 sigma + 2 %
        const double maxCov = (nEff < 30) ? 0.995 : confidence + 3*sd + 0.02;
        EXPECT_LT(c.fraction(), maxCov)
            << "nEff " << nEff << " sigma " << sigma;
    }
}

} // End anonymous namespace

TEST(Coverage, EqualParcelMasses)
{
    coverageTable(0, 0.95, 1);
}

TEST(Coverage, LognormalParcelMassesModerateSpread)
{
    // log-sd 0.5 (CV 0.53): about the spread of bounded importance weights
    coverageTable(0.5, 0.95, 1);
}

TEST(Coverage, LognormalParcelMassesWideSpread)
{
    // log-sd 1 (CV 1.3): S2 is itself uncertain at small counts; nominal
    // coverage from nEff = 30 on, 0.92 at nEff = 3 and of the one-sided
    // bound 0.94 at nEff = 10 (documented in docs/physics.md)
    coverageTable(1.0, 0.95, 30, 0.90);
}

TEST(Coverage, NinetyPercent)
{
    coverageTable(0.5, 0.90, 1);
}

// The difference of two independent deposits with the same expectation
// is flagged significant in about 1 - confidence of the repetitions
TEST(Coverage, DifferenceFalsePositiveRate)
{
    std::mt19937_64 gen(7);
    const double sigma = 1.0, lambda = 50*std::exp(1.0);   // nEff ~ 50
    std::poisson_distribution<long> count(lambda);
    std::lognormal_distribution<double> mass(-0.5*sigma*sigma, sigma);
    const int R = 4000;
    int significant = 0;
    for (int r = 0; r < R; ++r)
    {
        DepositSums s[2];
        for (DepositSums& si : s)
        {
            const long n = count(gen);
            for (long i = 0; i < n; ++i) si.add(mass(gen));
        }
        if (difference(s[0], s[1]).significant) ++significant;
    }
    const double rate = double(significant)/R;
    const double sd = std::sqrt(0.05*0.95/R);
    std::printf("  false-positive rate %.4f (nominal 0.05, sd %.4f)\n",
                rate, sd);
    EXPECT_NEAR(rate, 0.05, 3*sd);
}


// ************************************************************************* //
