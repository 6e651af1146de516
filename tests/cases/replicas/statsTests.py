#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Script
#     tests/cases/replicas/statsTests.py
#
# Description
#     Unit tests of the replica statistics (bin/snowReplicaStats.py):
#     Student's t quantiles against Abramowitz & Stegun table 26.10 (and
#     the closed forms for 1 and 2 degrees of freedom), the t CDF against
#     its closed forms for 1, 2 and 3 degrees of freedom, the replica mean
#     and standard error by hand, Welch's degrees of freedom in its limits,
#     and the coverage of the t and Welch intervals in 4000 simulated
#     repetitions (binomial sd 0.0034: band 0.95 -+ 0.015).
#     Run: python3 statsTests.py (exit 1 on a failure).
#------------------------------------------------------------------------------
import math
import os
import random
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', '..', 'bin'))
import snowReplicaStats as rs              # noqa: E402


class TQuantile(unittest.TestCase):
    # A&S table 26.10 (percentage points of the t distribution), Q = 0.025
    # one-sided (0.05 two-sided), to the digits of the table
    table975 = {1: 12.7062, 2: 4.30265, 3: 3.18245, 4: 2.77645,
                5: 2.57058, 7: 2.36462, 10: 2.22814, 20: 2.08596,
                30: 2.04227, 60: 2.00030, 120: 1.97993}

    def test_table(self):
        for nu, t in self.table975.items():
            self.assertAlmostEqual(rs.tQuantile(0.975, nu), t,
                                   delta=6e-6*t, msg='nu %d' % nu)
        # other columns of table 26.10: Q = 0.05 and 0.005
        self.assertAlmostEqual(rs.tQuantile(0.95, 10), 1.81246, delta=1e-5)
        self.assertAlmostEqual(rs.tQuantile(0.995, 7), 3.49948, delta=1e-5)
        self.assertAlmostEqual(rs.tQuantile(0.025, 7), -2.36462, delta=1e-5)

    def test_normal_limit(self):
        self.assertAlmostEqual(rs.tQuantile(0.975, math.inf),
                               1.959963984540054, delta=1e-9)
        self.assertAlmostEqual(rs.tQuantile(0.975, 1e7), 1.959964,
                               delta=1e-5)

    def test_closed_forms(self):
        for p in (0.6, 0.9, 0.975, 0.999):
            self.assertAlmostEqual(rs.tQuantile(p, 1),
                                   math.tan(math.pi*(p - 0.5)),
                                   delta=1e-9*rs.tQuantile(p, 1))
            self.assertAlmostEqual(rs.tQuantile(p, 2),
                                   (2*p - 1)/math.sqrt(2*p*(1 - p)),
                                   delta=1e-9*rs.tQuantile(p, 2))

    def test_cdf_closed_forms(self):
        for t in (-3.0, -0.5, 0.0, 0.7, 2.0, 10.0):
            self.assertAlmostEqual(rs.tCdf(t, 1), 0.5 + math.atan(t)/math.pi,
                                   delta=1e-12)
            self.assertAlmostEqual(rs.tCdf(t, 2),
                                   0.5 + t/(2*math.sqrt(2 + t*t)),
                                   delta=1e-12)
            x = t/math.sqrt(3)
            self.assertAlmostEqual(
                rs.tCdf(t, 3),
                0.5 + (x/(1 + x*x) + math.atan(x))/math.pi, delta=1e-12)

    def test_bad_input(self):
        self.assertRaises(ValueError, rs.tQuantile, 1.0, 3)
        self.assertRaises(ValueError, rs.tQuantile, 0.9, 0)
        self.assertRaises(ValueError, rs.ReplicaEstimate, [1.0])


class Replicas(unittest.TestCase):
    def test_by_hand(self):
        e = rs.ReplicaEstimate([1.0, 2.0, 3.0, 4.0], [0.1, 0.2, 0.2, 0.1])
        self.assertAlmostEqual(e.mean, 2.5)
        self.assertAlmostEqual(e.sd, math.sqrt(5/3.0))
        self.assertAlmostEqual(e.stdErr, math.sqrt(5/3.0/4))
        self.assertEqual(e.dof, 3)
        self.assertAlmostEqual(e.low, 2.5 - 3.18245*math.sqrt(5/12.0),
                               delta=1e-4)
        # parcel SE of the mean: sqrt(0.01+0.04+0.04+0.01)/4
        self.assertAlmostEqual(e.parcelStdErr, math.sqrt(0.1)/4)
        self.assertAlmostEqual(e.varianceRatio, (5/3.0)/(0.1/4))

    def test_largest_contribution(self):
        # w_M = 2 kg over R = 4 replicas: a = 0.5 kg in both upper ends,
        # high = mean + a + q sqrt(SE^2 + a^2) (snowStatistics.hpp's normal
        # branch for the mean of R runs); the lower ends are unchanged
        v, se = [1.0, 2.0, 3.0, 4.0], [0.1, 0.2, 0.2, 0.1]
        plain = rs.ReplicaEstimate(v, se)
        e = rs.ReplicaEstimate(v, se, largest=2.0)
        seR, seP = math.sqrt(5/12.0), math.sqrt(0.1)/4
        t, z = rs.tQuantile(0.975, 3), 1.959963984540054
        self.assertAlmostEqual(e.high, 3.0 + t*math.sqrt(seR**2 + 0.25))
        self.assertAlmostEqual(e.parcelHigh, 3.0 + z*math.sqrt(seP**2 + 0.25))
        self.assertAlmostEqual(e.low, plain.low)
        self.assertAlmostEqual(e.parcelLow, plain.parcelLow)
        self.assertAlmostEqual(plain.high, 2.5 + t*seR)
        # a = 0.5 > z seP = 0.155: one unseen parcel exceeds the parcel
        # interval; the replica one (t seR = 2.05) holds it
        self.assertTrue(e.tailDominated)
        self.assertFalse(plain.tailDominated)
        self.assertFalse(rs.ReplicaEstimate(v, [1.0]*4,
                                            largest=0.1).tailDominated)
        self.assertRaises(ValueError, rs.ReplicaEstimate, v, se, 0.95, -1.0)

    def test_difference_tail(self):
        # d = 1, SE 0.5, t from nu 14: one unseen parcel moves d by +0.3
        # (in b) or -2 (in a); significance from the widened interval
        w = rs.welch((1.0, 0.5, 7), (2.0, 0.5, 7))
        r = rs.withTail(w, 2.0, 0.3)
        t, se = w['t'], w['stdErr']
        self.assertAlmostEqual(r['high'], 1.3 + t*math.sqrt(se*se + 0.09))
        self.assertAlmostEqual(r['low'], -1.0 - t*math.sqrt(se*se + 4.0))
        self.assertFalse(r['significant'])
        self.assertTrue(r['tailDominated'])
        self.assertEqual(rs.withTail(w, 0.0, 0.0)['low'], w['low'])
        self.assertRaises(ValueError, rs.withTail, w, -1.0, 0.0)

    def test_welch_limits(self):
        # equal SE and dof: nu = 2 dof (the pooled t test)
        w = rs.welch((1.0, 0.5, 7), (2.0, 0.5, 7))
        self.assertAlmostEqual(w['dof'], 14.0)
        self.assertAlmostEqual(w['stdErr'], math.sqrt(0.5))
        self.assertAlmostEqual(w['t'], rs.tQuantile(0.975, 14))
        # one side exact: the other's dof
        w = rs.welch((1.0, 0.0, 7), (2.0, 0.5, 4))
        self.assertAlmostEqual(w['dof'], 4.0)
        # the p value of the interval's end is 0.05
        w = rs.welch((0.0, 1.0, 5), (2.5, 1.0, 9))
        d = w['t']*w['stdErr']
        w2 = rs.welch((0.0, 1.0, 5), (d, 1.0, 9))
        self.assertAlmostEqual(w2['p'], 0.05, delta=1e-9)


class Coverage(unittest.TestCase):
    n = 4000

    def test_t_interval(self):
        rnd = random.Random(1)
        hits = 0
        for _ in range(self.n):
            e = rs.ReplicaEstimate([rnd.gauss(3.0, 2.0) for _ in range(8)])
            hits += e.low <= 3.0 <= e.high
        self.assertLess(abs(hits/self.n - 0.95), 0.015, hits/self.n)
        # the normal interval with the replica SE is too narrow at R = 8
        rnd = random.Random(2)
        hits = 0
        for _ in range(self.n):
            e = rs.ReplicaEstimate([rnd.gauss(3.0, 2.0) for _ in range(8)])
            hits += abs(e.mean - 3.0) <= 1.959964*e.stdErr
        self.assertLess(hits/self.n, 0.935, hits/self.n)

    def test_welch_interval(self):
        rnd = random.Random(3)
        hits = 0
        for _ in range(self.n):
            a = rs.ReplicaEstimate([rnd.gauss(1.0, 1.0) for _ in range(8)])
            b = rs.ReplicaEstimate([rnd.gauss(1.5, 3.0) for _ in range(5)])
            w = rs.welch(a, b)
            hits += w['low'] <= 0.5 <= w['high']
        self.assertLess(abs(hits/self.n - 0.95), 0.015, hits/self.n)


if __name__ == '__main__':
    unittest.main()
