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
    Implementation of snowStatistics.hpp: special functions (normal and
    gamma/chi-square distribution and quantiles) and the deposit
    estimators.  See docs/physics.md, "Statistical uncertainty of deposits".

\*---------------------------------------------------------------------------*/

#include "snowStatistics.hpp"
#include "snowPhysics.hpp"
#include "snowInputChecks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace snowPhysics
{
namespace statistics
{

// * * * * * * * * * * * * * * Local helpers  * * * * * * * * * * * * * * * //

namespace
{

constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

//- Iteration limit of the series and continued fraction (convergence needs
//  about sqrt(a) terms near x = a; a = 1e6 still converges well inside it)
constexpr int maxTerms = 100000;

//- 0 < p < 1 (and not NaN)
void checkProbability(const char* parameter, double p)
{
    if (!(p > 0 && p < 1))
    {
        throwOutOfRange(parameter, p, "(0, 1)");
    }
}

//- x^a e^-x / Gamma(a), the common factor of P and Q (A&S 6.5.1); 0 at x = 0
double gammaPrefactor(double a, double x)
{
    if (x <= 0)
    {
        return 0;
    }
    return std::exp(a*std::log(x) - x - std::lgamma(a));
}

//- Series for P(a, x) (A&S 6.5.29): x^a e^-x/Gamma(a+1) sum x^n/(a+1)_n;
//  converges fast for x < a + 1
double gammaPSeries(double a, double x)
{
    double term = 1.0/a;
    double sum = term;
    for (int n = 1; n < maxTerms; ++n)
    {
        term *= x/(a + n);
        sum += term;
        if (std::abs(term) < std::abs(sum)*eps)
        {
            break;
        }
    }
    return sum*gammaPrefactor(a, x);
}

//- Continued fraction for Q(a, x) (A&S 6.5.31, Legendre), evaluated by the
//  modified Lentz method; converges fast for x > a + 1
double gammaQFraction(double a, double x)
{
    const double tiny = 1e-300;
    double b = x + 1.0 - a;
    double c = 1.0/tiny;
    double d = 1.0/b;
    double h = d;
    for (int i = 1; i < maxTerms; ++i)
    {
        const double an = -i*(i - a);
        b += 2.0;
        d = an*d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an/c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0/d;
        const double delta = d*c;
        h *= delta;
        if (std::abs(delta - 1.0) < eps)
        {
            break;
        }
    }
    return h*gammaPrefactor(a, x);
}

void checkGammaArgs(double a, double x)
{
    if (!(a > 0) || !std::isfinite(a))
    {
        throwOutOfRange("a", a, "(0, inf)");
    }
    if (!(x >= 0))
    {
        throwOutOfRange("x", x, "[0, inf]");
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Special functions  * * * * * * * * * * * * //

double normalCdf(double x)
{
    return 0.5*std::erfc(-x/std::sqrt(2.0));
}


double normalQuantile(double p)
{
    checkProbability("p", p);

    // Lower tail q <= 1/2; the upper tail by symmetry
    const double q = (p < 0.5) ? p : 1.0 - p;

    // Start: A&S 26.2.23 (|error| < 4.5e-4)
    const double t = std::sqrt(-2.0*std::log(q));
    double x =
      -(
            t
          - (2.515517 + 0.802853*t + 0.010328*t*t)
           /(1.0 + 1.432788*t + 0.189269*t*t + 0.001308*t*t*t)
        );

    // Newton on Phi(x) - q, x <= 0: Phi from erfc has full relative
    // precision in the lower tail.  Quadratic convergence: 3 steps suffice.
    for (int i = 0; i < 6; ++i)
    {
        const double f = normalCdf(x) - q;
        const double phi = std::exp(-0.5*x*x)/std::sqrt(2.0*pi);
        const double dx = f/phi;
        x -= dx;
        if (std::abs(dx) <= 1e-15*(1.0 + std::abs(x)))
        {
            break;
        }
    }

    return (p < 0.5) ? x : -x;
}


double gammaP(double a, double x)
{
    checkGammaArgs(a, x);
    if (x == 0)
    {
        return 0;
    }
    if (std::isinf(x))
    {
        return 1;
    }
    return (x < a + 1.0) ? gammaPSeries(a, x) : 1.0 - gammaQFraction(a, x);
}


double gammaQ(double a, double x)
{
    checkGammaArgs(a, x);
    if (x == 0)
    {
        return 1;
    }
    if (std::isinf(x))
    {
        return 0;
    }
    return (x < a + 1.0) ? 1.0 - gammaPSeries(a, x) : gammaQFraction(a, x);
}


double gammaQuantile(double p, double a)
{
    checkProbability("p", p);
    if (!(a > 0) || !std::isfinite(a))
    {
        throwOutOfRange("a", a, "(0, inf)");
    }

    // Solve f(x) = 0 with f increasing in x: in the lower half through P,
    // in the upper half through Q (so that p near 1 keeps its precision)
    const bool lowerTail = (p <= 0.5);
    const double target = lowerTail ? p : 1.0 - p;
    auto f = [&](double x)
    {
        return lowerTail ? gammaP(a, x) - target : target - gammaQ(a, x);
    };

    // Start: Wilson-Hilferty (A&S 26.4.17 for chi2 = 2x, nu = 2a), or for
    // small a or far lower tail the leading term P ~ x^a/Gamma(a+1)
    double x;
    const double t = 1.0/(9.0*a);
    const double base = 1.0 - t + normalQuantile(p)*std::sqrt(t);
    if (a >= 1 && base > 0.2)
    {
        x = a*base*base*base;
    }
    else
    {
        x = std::exp((std::log(p) + std::lgamma(a + 1.0))/a);
        if (!(x > 0) || !std::isfinite(x))
        {
            x = a;
        }
    }

    // Safeguarded Newton: keep a bracket [lo, hi] of the root and bisect
    // whenever the Newton step leaves it
    double lo = 0;
    double hi = inf;
    for (int iter = 0; iter < 1000; ++iter)
    {
        const double fx = f(x);
        if (fx == 0)
        {
            return x;
        }
        if (fx < 0)
        {
            lo = x;
        }
        else
        {
            hi = x;
        }

        const double density =
            std::exp((a - 1.0)*std::log(x) - x - std::lgamma(a));
        double xNew = x - fx/density;

        if (!std::isfinite(xNew) || xNew <= lo || xNew >= hi)
        {
            xNew = std::isfinite(hi) ? 0.5*(lo + hi) : 2.0*x + 1.0;
        }

        const double dx = std::abs(xNew - x);
        x = xNew;
        if (dx <= 1e-14*x || (std::isfinite(hi) && hi - lo <= 4*eps*hi))
        {
            break;
        }
    }
    return x;
}


double chiSquareCdf(double x, double k)
{
    if (!(k > 0) || !std::isfinite(k))
    {
        throwOutOfRange("k", k, "(0, inf)");
    }
    return gammaP(0.5*k, 0.5*x);
}


double chiSquareQuantile(double p, double k)
{
    if (!(k > 0) || !std::isfinite(k))
    {
        throwOutOfRange("k", k, "(0, inf)");
    }
    return 2.0*gammaQuantile(p, 0.5*k);
}


// * * * * * * * * * * * * * * * * Deposit sums  * * * * * * * * * * * * * * //

void DepositSums::add(double x_kg)
{
    checkNonNegative("x_kg", x_kg);
    n += 1;
    sum_kg += x_kg;
    sumSqr_kg2 += x_kg*x_kg;
    max_kg = std::max(max_kg, x_kg);
}


DepositSums& DepositSums::operator+=(const DepositSums& other)
{
    n += other.n;
    sum_kg += other.sum_kg;
    sumSqr_kg2 += other.sumSqr_kg2;
    max_kg = std::max(max_kg, other.max_kg);
    return *this;
}


// * * * * * * * * * * * * * * * * Estimators  * * * * * * * * * * * * * * * //

double standardError(double sumSqr_kg2)
{
    checkNonNegative("sumSqr_kg2", sumSqr_kg2);
    return std::sqrt(sumSqr_kg2);
}


double effectiveCount(double sum_kg, double sumSqr_kg2)
{
    checkNonNegative("sum_kg", sum_kg);
    checkNonNegative("sumSqr_kg2", sumSqr_kg2);
    return (sumSqr_kg2 > 0) ? sum_kg*sum_kg/sumSqr_kg2 : 0.0;
}


const char* intervalMethodName(IntervalMethod m)
{
    switch (m)
    {
        case IntervalMethod::normal: return "normal";
        case IntervalMethod::scaledPoisson: return "scaledPoisson";
        case IntervalMethod::zeroCount: return "zeroCount";
    }
    return "unknown";
}


namespace
{

//- Checks shared by the estimators; true if the deposit is empty
bool checkSums
(
    const DepositSums& sums, double parcelMass_kg,
    double confidence, double nEffNormal
)
{
    checkNonNegative("n", sums.n);
    checkNonNegative("sum_kg", sums.sum_kg);
    checkNonNegative("sumSqr_kg2", sums.sumSqr_kg2);
    checkNonNegative("max_kg", sums.max_kg);
    checkPositive("parcelMass_kg", parcelMass_kg);
    checkProbability("confidence", confidence);
    if (!(nEffNormal >= 1))
    {
        throwOutOfRange("nEffNormal", nEffNormal, "[1, inf]");
    }
    if (sums.n == 0 || sums.sum_kg == 0)
    {
        return true;
    }

    // Non-negative contributions: 0 < sum x^2 <= (sum x)^2 (nEff >= 1) and
    // S2/M <= x_max <= M; a relative slack of 1e-9 for round-off
    const double slack = 1.0 + 1e-9;
    if
    (
        !(sums.sumSqr_kg2 > 0)
     || sums.sumSqr_kg2 > sums.sum_kg*sums.sum_kg*slack
    )
    {
        throwOutOfRange
        (
            "sumSqr_kg2", sums.sumSqr_kg2,
            "(0, sum_kg^2 = " + numberString(sums.sum_kg*sums.sum_kg)
          + "] (a sum of squares of non-negative masses)"
        );
    }
    const double s = sums.sumSqr_kg2/sums.sum_kg;
    if (!(sums.max_kg*slack >= s && sums.max_kg <= sums.sum_kg*slack))
    {
        throwOutOfRange
        (
            "max_kg", sums.max_kg,
            "[sumSqr_kg2/sum_kg = " + numberString(s) + ", sum_kg = "
          + numberString(sums.sum_kg) + "] (the largest of the contributions)"
        );
    }
    return false;
}

//- Gamma upper end at probability p: the deposit with one more parcel of
//  mass max(x_max, parcelMass) (Fay & Feuer 1997), as a scaled Poisson
//  count.  For an empty deposit: parcelMass G^-1(p; 1) = -ln(1-p) parcelMass
double gammaUpper(const DepositSums& sums, double parcelMass_kg, double p)
{
    const double w = std::max(sums.max_kg, parcelMass_kg);
    const double M = sums.sum_kg + w;
    const double S2 = sums.sumSqr_kg2 + w*w;
    return S2/M*gammaQuantile(p, M*M/S2);
}


// Normal upper end at probability p with the same added parcel of mass
// w = max(x_max, parcelMass): M' + z_p sqrt(S2') (M' = M + w,
// S2' = S2 + w^2), so that the largest possible contribution is in the
// upper end at every nEff
double normalUpper(const DepositSums& sums, double parcelMass_kg, double p)
{
    const double w = std::max(sums.max_kg, parcelMass_kg);
    return
        sums.sum_kg + w
      + normalQuantile(p)*std::sqrt(sums.sumSqr_kg2 + w*w);
}

} // End anonymous namespace


Interval confidenceInterval
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence,
    double nEffNormal
)
{
    const bool empty = checkSums(sums, parcelMass_kg, confidence, nEffNormal);
    const double alpha = 1.0 - confidence;

    Interval ci;
    if (empty)
    {
        // P(N = 0 | lambda) = exp(-lambda): Garwood's upper end -ln(alpha/2)
        ci.lower_kg = 0;
        ci.upper_kg = -std::log(0.5*alpha)*parcelMass_kg;
        ci.method = IntervalMethod::zeroCount;
        return ci;
    }

    const double nEff = sums.sum_kg*sums.sum_kg/sums.sumSqr_kg2;
    if (nEff >= nEffNormal)
    {
        const double z = normalQuantile(1.0 - 0.5*alpha);
        const double se = std::sqrt(sums.sumSqr_kg2);
        // The expected deposit is not negative: the lower end stops at 0
        // (only reached if nEffNormal < z^2)
        ci.lower_kg = std::max(0.0, sums.sum_kg - z*se);
        ci.upper_kg = normalUpper(sums, parcelMass_kg, 1.0 - 0.5*alpha);
        ci.method = IntervalMethod::normal;
    }
    else
    {
        // M/s, s = S2/M, as a Poisson count of nEff parcels (Garwood):
        // lambda >= chi2_{alpha/2}(2 nEff)/2; the upper end with one more
        // parcel
        const double s = sums.sumSqr_kg2/sums.sum_kg;
        ci.lower_kg = s*gammaQuantile(0.5*alpha, nEff);
        ci.upper_kg = gammaUpper(sums, parcelMass_kg, 1.0 - 0.5*alpha);
        ci.method = IntervalMethod::scaledPoisson;
    }
    return ci;
}


double upperBound
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence,
    double nEffNormal
)
{
    const bool empty = checkSums(sums, parcelMass_kg, confidence, nEffNormal);
    if
    (
        !empty
     && sums.sum_kg*sums.sum_kg/sums.sumSqr_kg2 >= nEffNormal
    )
    {
        return normalUpper(sums, parcelMass_kg, confidence);
    }
    return gammaUpper(sums, parcelMass_kg, confidence);
}


double zeroCountUpperBound(double parcelMass_kg, double confidence)
{
    checkPositive("parcelMass_kg", parcelMass_kg);
    checkProbability("confidence", confidence);
    // P(N = 0 | lambda) = exp(-lambda) = 1 - confidence at the bound
    return -std::log1p(-confidence)*parcelMass_kg;
}


double Estimate::relativeHalfWidth() const
{
    if (!(mass_kg > 0))
    {
        return inf;
    }
    return 0.5*(interval.upper_kg - interval.lower_kg)/mass_kg;
}


Estimate estimate
(
    const DepositSums& sums,
    double parcelMass_kg,
    double confidence,
    double nEffNormal
)
{
    Estimate e;
    e.interval = confidenceInterval(sums, parcelMass_kg, confidence, nEffNormal);
    e.upperBound_kg = upperBound(sums, parcelMass_kg, confidence, nEffNormal);
    e.n = sums.n;
    e.mass_kg = sums.sum_kg;
    e.standardError_kg = std::sqrt(sums.sumSqr_kg2);
    e.nEff = effectiveCount(sums.sum_kg, sums.sumSqr_kg2);
    e.largest_kg = std::max(sums.max_kg, parcelMass_kg);
    e.tailDominated =
        e.largest_kg
      > normalQuantile(1.0 - 0.5*(1.0 - confidence))*e.standardError_kg;
    return e;
}


Difference difference
(
    const DepositSums& a,
    const DepositSums& b,
    double confidence
)
{
    checkProbability("confidence", confidence);
    checkNonNegative("a.sumSqr_kg2", a.sumSqr_kg2);
    checkNonNegative("b.sumSqr_kg2", b.sumSqr_kg2);

    Difference d;
    d.difference_kg = a.sum_kg - b.sum_kg;
    d.standardError_kg = std::sqrt(a.sumSqr_kg2 + b.sumSqr_kg2);
    const double z = normalQuantile(1.0 - 0.5*(1.0 - confidence));
    d.lower_kg = d.difference_kg - z*d.standardError_kg;
    d.upper_kg = d.difference_kg + z*d.standardError_kg;
    d.significant = (d.lower_kg > 0 || d.upper_kg < 0);
    return d;
}


// ************************************************************************* //

} // End namespace statistics
} // End namespace snowPhysics

// ************************************************************************* //
