#!/usr/bin/env python3
"""phongdiff's FLIP against NVIDIA's reference implementation, pair by pair (docs/flip.md).

    scripts/flip-agreement.py --phongdiff build/app/phongdiff --reference-tool FLIP_BIN \\
        [--reference-source FLIP_CHECKOUT] [--markdown TABLE.md] PAIRS_DIR

PAIRS_DIR holds one folder per pair: ref.png + test.png (LDR-FLIP) or ref.exr + test.exr
(HDR-FLIP), and optionally a file `options` with lines `ppd P`, `tonemapper aces|hable|reinhard`
or `mode ldr` (LDR-FLIP of linear EXRs, which the reference tool cannot be asked for; its
library can). For each pair the reference tool (FLIP_BIN, the `flip` program of
github.com/NVlabs/flip) and `phongdiff compare REF TEST --flip` run on the same files, and the
pooled figures are compared: the mean within 1e-5 and the weighted median within 1e-4. With
--reference-source (a checkout of that repository) scripts/flip-agreement/reference_values.cpp
is compiled against it and compares every pixel: at least 99.9 % within 1e-3. Nothing of the
reference is in this repository; it is only run.

Exit status 0 when every pair meets every bound, 1 otherwise, 2 on bad arguments.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

MEAN_BOUND = 1e-5
MEDIAN_BOUND = 1e-4
PIXEL_BOUND = 1e-3
PIXEL_SHARE = 0.999


def read_options(folder):
    options = {}
    path = os.path.join(folder, 'options')
    if os.path.exists(path):
        for line in open(path):
            words = line.split()
            if len(words) == 2:
                options[words[0]] = words[1]
    return options


def pair_files(folder):
    for ext in ('png', 'exr'):
        ref, test = os.path.join(folder, 'ref.' + ext), os.path.join(folder, 'test.' + ext)
        if os.path.exists(ref) and os.path.exists(test):
            return ref, test
    return None


def run_reference_tool(tool, ref, test, options, work):
    """The tool's printed figures (6 decimals), or None where it cannot be asked (mode ldr)."""
    if options.get('mode') == 'ldr' and ref.endswith('.exr'):
        return None
    cmd = [tool, '-r', ref, '-t', test, '-nerm', '-nexm', '-v', '2', '-d', work]
    if 'ppd' in options:
        cmd += ['-ppd', options['ppd']]
    if 'tonemapper' in options:
        cmd += ['-tm', options['tonemapper']]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    figures = {}
    for key, name in (('mean', 'Mean'), ('weighted_median', 'Weighted median'),
                      ('weighted_q1', '1st weighted quartile'),
                      ('weighted_q3', '3rd weighted quartile'), ('min', 'Min'), ('max', 'Max')):
        m = re.search(r'^\s*' + re.escape(name) + r':\s*(\S+)', out, re.M)
        figures[key] = float(m.group(1)) if m else None
    for key, name in (('start', 'Start exposure'), ('stop', 'Stop exposure'),
                      ('count', 'Number of exposures')):
        m = re.search(r'^\s*' + re.escape(name) + r':\s*(\S+)', out, re.M)
        if m:
            figures.setdefault('exposures', {})[key] = float(m.group(1))
    return figures


def run_phongdiff(phongdiff, ref, test, options, work):
    values = os.path.join(work, 'ours.exr')
    metrics = os.path.join(work, 'ours.json')
    mode = options.get('mode')
    cmd = [phongdiff, 'compare', ref, test, '--flip' + ('=' + mode if mode else ''),
           '--json', metrics, '--flip-values', values]
    if 'ppd' in options:
        cmd += ['--ppd', options['ppd']]
    if 'tonemapper' in options:
        cmd += ['--flip-tonemapper', options['tonemapper']]
    subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.load(open(metrics))['flip'], values


def run_per_pixel(helper, ref, test, options, ours, work):
    cmd = [helper, ref, test, os.path.join(work, 'reference.raw'), '--ours', ours]
    if 'ppd' in options:
        cmd += ['--ppd', options['ppd']]
    if 'tonemapper' in options:
        cmd += ['--tone-mapper', options['tonemapper']]
    if 'mode' in options:
        cmd += ['--mode', options['mode']]
    return json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)


def build_helper(source, work):
    helper = os.path.join(work, 'reference_values')
    here = os.path.dirname(os.path.abspath(__file__))
    subprocess.run(['g++', '-O3', '-DNDEBUG', '-fopenmp', '-std=c++17', '-w',
                    '-I', os.path.join(source, 'src', 'cpp'),
                    os.path.join(here, 'flip-agreement', 'reference_values.cpp'), '-o', helper],
                   check=True)
    return helper


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--phongdiff', required=True)
    parser.add_argument('--reference-tool', required=True)
    parser.add_argument('--reference-source')
    parser.add_argument('--markdown')
    parser.add_argument('pairs')
    args = parser.parse_args()
    folders = sorted(f for f in os.listdir(args.pairs)
                     if pair_files(os.path.join(args.pairs, f)))
    if not folders:
        print(f'{args.pairs}: no pair folders (ref.png + test.png or ref.exr + test.exr)',
              file=sys.stderr)
        return 2
    rows, failures = [], 0
    with tempfile.TemporaryDirectory() as work:
        helper = build_helper(args.reference_source, work) if args.reference_source else None
        for name in folders:
            folder = os.path.join(args.pairs, name)
            ref, test = pair_files(folder)
            options = read_options(folder)
            print(f'{name} ...', file=sys.stderr, flush=True)
            ours, values = run_phongdiff(args.phongdiff, ref, test, options, work)
            theirs = run_reference_tool(args.reference_tool, ref, test, options, work)
            pixels = run_per_pixel(helper, ref, test, options, values, work) if helper else None
            if theirs is None:  # only the library can be asked: its pooled figures
                theirs = pixels
            mean = abs(ours['mean'] - theirs['mean'])
            median = abs(ours['weighted_median'] - theirs['weighted_median'])
            share = pixels['share_within_1e-3'] if pixels else None
            ok = mean <= MEAN_BOUND and median <= MEDIAN_BOUND and (
                share is None or share >= PIXEL_SHARE)
            failures += not ok
            rows.append((name, ours['mode'], ours['mean'], mean, median, share,
                         pixels['max_abs_diff'] if pixels else None, ok))
    lines = ['| pair | mode | mean | mean diff | weighted median diff | pixels within 1e-3 | '
             'largest pixel diff | |', '|---|---|---:|---:|---:|---:|---:|---|']
    for name, mode, value, mean, median, share, worst, ok in rows:
        lines.append(f'| {name} | {mode} | {value:.6f} | {mean:.2g} | {median:.2g} | ' +
                     (f'{100 * share:.4f} %' if share is not None else 'n/a') + ' | ' +
                     (f'{worst:.2g}' if worst is not None else 'n/a') + f' | {"ok" if ok else "FAIL"} |')
    table = '\n'.join(lines) + '\n'
    print(table, end='')
    print(f'{len(rows) - failures} of {len(rows)} pairs within every bound (mean {MEAN_BOUND}, '
          f'weighted median {MEDIAN_BOUND}, {100 * PIXEL_SHARE} % of pixels within {PIXEL_BOUND})')
    if args.markdown:
        open(args.markdown, 'w').write(table)
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
