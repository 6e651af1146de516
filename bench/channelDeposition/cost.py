#!/usr/bin/env python3
# -----------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#     This file is part of snowFoam, an add-on to OpenFOAM.
#
# Script
#     cost.py WORK MESH MODEL...
#
# Description
#     The report of bench/channelDeposition/Allrun -cost: for each model's
#     callgrind run in WORK/cost-MESH-MODEL, the inclusive instructions (Ir)
#     of KinematicCloud::evolveCloud (callgrind_annotate --inclusive=yes),
#     per parcel step (the sum over the time steps of the parcels in flight,
#     from the log) and per tracking sub-step (snowParcelWork's count), and
#     the ratio of each model to the stock one (a markdown table on stdout).
# -----------------------------------------------------------------------------
import os
import re
import subprocess
import sys

work, mesh, models = sys.argv[1], sys.argv[2], sys.argv[3:]


def evolveIr(path):
    """Largest inclusive Ir of a ...::evolveCloud line of callgrind_annotate."""
    best = 0
    for line in open(path, errors='replace'):
        if '::evolveCloud' in line:
            m = re.match(r'\s*([\d,]+)', line)
            if m:
                best = max(best, int(m.group(1).replace(',', '')))
    if not best:
        sys.exit('cost.py: no evolveCloud in %s' % path)
    return best


def steps(path):
    """Parcel steps (sum of the parcels in flight) and tracking sub-steps."""
    inFlight, sub, current = 0, None, None
    for line in open(path, errors='replace'):
        if line.startswith('Time = '):
            if current is not None:
                inFlight += current
            current = None
        elif 'Current number of parcels' in line:
            current = float(line.split('=')[1])
        elif line.startswith('Parcel work of cloud'):
            sub = float(re.search(r'\): ([\d.e+]+) parcel steps',
                                  line).group(1))
    if current is not None:
        inFlight += current
    if not inFlight or sub is None:
        sys.exit('cost.py: no parcel counts in %s' % path)
    return inFlight, sub


rows = {}
for model in models:
    d = os.path.join(work, 'cost-%s-%s' % (mesh, model))
    ir = evolveIr(os.path.join(d, 'callgrind.txt'))
    ps, sub = steps(os.path.join(d, 'log.snowParcelFoam'))
    rows[model] = (ir, ps, sub)

date = subprocess.run(['date', '-u', '+%Y-%m-%d %H:%M UTC'],
                      capture_output=True, text=True).stdout.strip()
print('## Cost per parcel step, %s mesh (%s)' % (mesh, date))
print()
print('callgrind instruction counts (load-independent) of '
      '`KinematicCloud::evolveCloud`, inclusive; 1000 tracers and 1000 '
      'parcels at tau+ 10, 20 time steps of 1e-4 s.')
print()
print('| model | Ir of evolveCloud | parcel steps | sub-steps | sub-steps per '
      'parcel step | Ir per parcel step | ratio to stock | Ir per sub-step |')
print('|---|---:|---:|---:|---:|---:|---:|---:|')
ref = rows.get('stock')
for model, (ir, ps, sub) in rows.items():
    ratio = ('%.2f' % ((ir/ps)/(ref[0]/ref[1]))) if ref else '-'
    print('| %s | %.4g | %d | %d | %.2f | %.0f | %s | %.0f |' % (
        'snowCRW' if model == 'crw' else 'stock (stochasticDispersionRAS)',
        ir, ps, sub, sub/ps, ir/ps, ratio, ir/sub))
print()
