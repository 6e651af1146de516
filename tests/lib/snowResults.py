#!/usr/bin/env python3
#------------------------------------------------------------------------------
# snowFoam: snow deposition on vehicles | Copyright (C) 2026 snowFoam developers
# License: GPL-3.0-or-later (see LICENSE)
#
# Module
#     tests/lib/snowResults.py
#
# Description
#     Readers for the case tests (standard library only): OpenFOAM ASCII
#     lagrangian fields, patch values of the snow deposit fields, the
#     snowInteraction time series, snowRegimeMap tables and the parcel hits
#     recorded by the stock patchPostProcessing.
#------------------------------------------------------------------------------
import os
import re
import subprocess


def _strip_header(text):
    """Body of an OpenFOAM ASCII file after the FoamFile dictionary."""
    text = re.sub(r'/\*.*?\*/', '', text, flags=re.S)
    text = re.sub(r'//[^\n]*', '', text)
    i = text.find('FoamFile')
    if i >= 0:
        j = text.find('}', i)
        text = text[j + 1:]
    return text


def read_list(path):
    """An OpenFOAM ASCII list of scalars, labels or vectors."""
    body = _strip_header(open(path).read()).strip()
    m = re.match(r'(\d+)\s*\((.*)\)', body, flags=re.S)
    if not m:
        m = re.match(r'(\d+)\s*\{(.*)\}', body, flags=re.S)
        if m:                       # uniform list N{value} or N{(x y z)}
            v = m.group(2).strip()
            if v.startswith('('):
                return [tuple(float(x) for x in v[1:-1].split())] \
                    * int(m.group(1))
            return [float(v)]*int(m.group(1))
        if body == '' or body.startswith('0'):
            return []
        raise ValueError('not a list: ' + path)
    n, content = int(m.group(1)), m.group(2)
    if '(' in content:
        items = [tuple(float(x) for x in v.split())
                 for v in re.findall(r'\(([^()]*)\)', content)]
    else:
        items = [float(x) for x in content.split()]
    if len(items) != n:
        raise ValueError('%s: %d items, header says %d' % (path, len(items), n))
    return items


def lagrangian(case, time, cloud='kinematicCloud', field='U'):
    path = os.path.join(case, str(time), 'lagrangian', cloud, field)
    if not os.path.exists(path):
        return []
    return read_list(path)


def patch_values(case, time, field, patch):
    """Patch values of a volScalarField (list of floats)."""
    text = _strip_header(open(os.path.join(case, str(time), field)).read())
    i = text.find('boundaryField')
    m = re.search(r'\b' + re.escape(patch) + r'\s*\{', text[i:])
    if not m:
        raise KeyError('%s: no patch %s' % (field, patch))
    block = text[i + m.end():]
    block = block[:block.find('}')]
    mv = re.search(r'value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\((.*?)\)',
                   block, flags=re.S)
    if mv:
        return [float(x) for x in mv.group(2).split()]
    mu = re.search(r'value\s+uniform\s+([^;]+);', block)
    if mu:
        return [float(mu.group(1))]
    return []


def time_series(path):
    """Columns of a snowInteraction.dat-like file: dict name -> list."""
    names, rows = None, []
    for line in open(path):
        if line.startswith('#'):
            parts = line[1:].split()
            if parts and parts[0] == 'Time':
                names = parts
            continue
        if line.strip():
            rows.append([float(x) for x in line.split()])
    if names is None:
        raise ValueError('no column header in ' + path)
    return {n: [r[k] for r in rows] for k, n in enumerate(names)}


def sensor_rows(case, sensor, start='0'):
    """Rows of postProcessing/snowSensors/<start>/<sensor>.dat, each a dict
    column name -> value (the names of the '# Time ...' header)."""
    path = os.path.join(case, 'postProcessing', 'snowSensors', start,
                        sensor + '.dat')
    series = time_series(path)
    names = list(series)
    return [dict(zip(names, vals)) for vals in zip(*series.values())]


def interaction_series(case, start='0', cloud='kinematicCloud'):
    """The snowInteraction per-patch time series of a run of case started
    at start, with the columns of the snowMassBalance series of the same
    run (massInjected, massInitial, massAirborne, massDeposited,
    massEscaped, massBalanceError) added: both have a row every step."""
    pp = os.path.join(case, 'postProcessing', 'lagrangian', cloud)
    ts = time_series(os.path.join(pp, 'patchInteractionModel', start,
                                  'snowInteraction.dat'))
    mb = time_series(os.path.join(pp, 'snowMassBalance', start,
                                  'snowMassBalance.dat'))
    if len(mb['Time']) != len(ts['Time']) or any(
            abs(a - b) > 1e-12*max(1.0, abs(a))
            for a, b in zip(mb['Time'], ts['Time'])):
        raise ValueError('%s: the snowInteraction and snowMassBalance series'
                         ' have different times' % pp)
    for name, column in mb.items():
        if name != 'Time':
            ts[name] = column
    return ts


def patch_hits(case, patch, cloud='kinematicCloud',
               name='patchPostProcessing1'):
    """The parcel hits on patch recorded by the stock cloud function object
    patchPostProcessing (OpenFOAM's, not snowFoam's code) of case: the
    <patch>.post files of every write-time directory of
    postProcessing/lagrangian/<cloud>/<name>, each row a dict of the
    header's columns (Time, currentProc and the filtered parcel
    properties, scalars only), sorted by time.  The property mass is added
    if nParticle, d and rho are there: nParticle rho pi d^3/6 [kg]."""
    import glob
    import math
    rows = []
    for path in glob.glob(os.path.join(case, 'postProcessing', 'lagrangian',
                                       cloud, name, '*', patch + '.post')):
        names = None
        for line in open(path):
            if line.startswith('#'):
                names = line[1:].split()
            elif line.strip():
                row = dict(zip(names, (float(x) for x in line.split())))
                if 'nParticle' in row and 'd' in row and 'rho' in row:
                    row['mass'] = row['nParticle']*row['rho'] \
                        * math.pi*row['d']**3/6
                rows.append(row)
    return sorted(rows, key=lambda r: r['Time'])


def regime_map(args):
    """Run snowRegimeMap ARGS; rows as dicts keyed by the header names."""
    out = subprocess.run(['snowRegimeMap'] + args, check=True,
                         stdout=subprocess.PIPE, universal_newlines=True).stdout
    names, rows = None, []
    for line in out.splitlines():
        if line.startswith('# Vi') or line.startswith('# R_m'):
            names = line[1:].split()
        elif line and not line.startswith('#'):
            vals = line.split()
            row = {}
            for n, v in zip(names, vals):
                try:
                    row[n] = float(v)
                except ValueError:
                    row[n] = v
            rows.append(row)
    return rows


def check(ok, message, failures):
    print(('ok     ' if ok else 'FAILED ') + message)
    if not ok:
        failures.append(message)
