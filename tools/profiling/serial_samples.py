#!/usr/bin/env python3
"""Where the second thread waits: the first thread's serial samples, by function.

Reads `perf script` output of a run recorded with call graphs, for example

    perf record -g -F 4000 -o run.perf build/tools/curvesmooth IN.png -o out.png --threads 2 -q
    perf script -i run.perf | python3 tools/profiling/serial_samples.py

(build with -DCMAKE_CXX_FLAGS="-fno-omit-frame-pointer -g" for names; GLIBC_TUNABLES=glibc.malloc.hugetlb=1 keeps
the command line from starting itself again). The thread with the most samples is the first one. One of its samples
counts as serial when no other thread has a sample outside libgomp (spinning in a barrier is waiting) within
`--window` seconds of it. Prints the first thread's samples, how many were serial, and the serial ones by function:
the innermost frame, or for kernel samples the kernel function and the first user frame that led to it (page
clearing shows as K:clear_page_erms<caller).
"""
import argparse
import bisect
import collections
import re
import sys

FRAME = re.compile(r'\s*[0-9a-f]+ (.*) \((.*)\)')


def samples(lines):
    """(thread id, time, frames) per sample; frames as (symbol, object) innermost first."""
    block = []
    for line in lines:
        if line.strip():
            block.append(line.rstrip('\n'))
            continue
        if block:
            yield parse(block)
        block = []
    if block:
        yield parse(block)


def parse(block):
    head = block[0].split()
    frames = [m.groups() for m in (FRAME.match(line) for line in block[1:]) if m]
    return head[1], float(head[2].rstrip(':')), frames


def name(frames):
    kernel = None
    for symbol, dso in frames:
        symbol = symbol.replace('(anonymous namespace)', 'anon').split('+')[0].split('(')[0][:70]
        where = dso.rsplit('/', 1)[-1][:16]
        if 'kernel' in dso:
            kernel = kernel or symbol
            continue
        return ('K:%s<' % kernel if kernel else '') + symbol + '|' + where
    return 'K:' + kernel if kernel else '?'


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--window', type=float, default=0.0004, help='seconds around a sample (default 0.0004)')
    parser.add_argument('--top', type=int, default=40, help='functions to print (default 40)')
    args = parser.parse_args()
    recorded = list(samples(sys.stdin))
    if not recorded:
        sys.exit('serial_samples: no samples on standard input (pipe `perf script` output in)')
    first = collections.Counter(tid for tid, _, _ in recorded).most_common(1)[0][0]
    busy = sorted(t for tid, t, frames in recorded if tid != first and 'libgomp' not in (frames[0][1] if frames else ''))
    serial = collections.Counter()
    total = 0
    for tid, t, frames in recorded:
        if tid != first:
            continue
        total += 1
        k = bisect.bisect_left(busy, t - args.window)
        if k < len(busy) and busy[k] <= t + args.window:
            continue
        serial[name(frames)] += 1
    count = sum(serial.values())
    print('first thread %s: %d samples, %d serial (%.0f %%)' % (first, total, count, 100.0 * count / max(total, 1)))
    for function, n in serial.most_common(args.top):
        print('%7d  %s' % (n, function))


if __name__ == '__main__':
    main()
