#!/usr/bin/env python3
"""Doc-tests: run every command block of the documentation and compare its output.

usage: doctest.py [-v] [--bin PROGRAM] DOC.md ...

A command block is a fenced block whose info string starts with `console`:

    ```console rtol=1e-9
    $ bin/immix hcs -mu 4 -x1 0.5 | cut -f 7,10
    lambda	gamma
    -0.163871473612	1.17646363082
    ```

Lines starting with "$ " are commands (a line ending in a backslash continues on the next
line), the lines after a command up to the next "$ " are its expected output (stdout and
stderr together).  Each command runs with /bin/sh from the repository root, in order, one
shell per block (so a `cd` or a variable lasts for the block).  The output is compared token
by token (whitespace-separated): tokens that are numbers in both texts agree when
|got - want| <= rtol |want| + atol, every other token must be equal.  A line "..." in the
expected output matches any number of lines.  The tolerance is stated in the info string
(`rtol=R`, `atol=A`; a block without `rtol=` uses rtol=0 and atol=0: exact numbers).
`console norun` blocks are shown, not run (make run, make test: long, and the doc-tests are
part of make test).  A fenced block whose info string carries `file=PATH` (PATH under
build/guide/) is written to PATH before the command blocks after it run, so the C and Python
programs of the guide are the ones compiled and run (every file block is written before
the first command block runs; command blocks must not depend on each other's files, since
they run two at a time).  Blocks with another info string (sh,
c, python without file=, text) are not run; the runner refuses sh/bash blocks whose lines
start with "$ " (a command block must say `console`).

--bin PROGRAM replaces "bin/immix" in the commands (the sanitizer build).  Prints one PASS or
FAIL line per command and "N passed, M failed"; exit status 1 if any failed.
"""
import concurrent.futures
import math
import os
import re
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
NUM = re.compile(r'^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^[-+]?(inf|nan)$', re.I)
FENCE = re.compile(r'^(\s*)(```+)(.*)$')


def blocks(path):
    """(line number, info string, lines) of every fenced block of a markdown file"""
    out, lines = [], open(path, encoding='utf-8').read().split('\n')
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, ticks, info = m.group(1), m.group(2), m.group(3).strip()
        body, j = [], i + 1
        while j < len(lines) and not re.match(r'^\s*' + ticks + r'\s*$', lines[j]):
            body.append(lines[j][len(indent):] if lines[j].startswith(indent) else lines[j])
            j += 1
        out.append((i + 1, info, body))
        i = j + 1
    return out


def options(info):
    opts = {}
    for w in info.split()[1:]:
        k, _, v = w.partition('=')
        opts[k] = v
    return opts


def commands(body):
    """[(command, expected lines)] of a console block"""
    cmds, cur = [], None
    it = iter(body)
    for line in it:
        if line.startswith('$ '):
            cmd = line[2:]
            while cmd.endswith('\\'):
                cmd = cmd[:-1] + '\n' + next(it, '')
            cur = [cmd, []]
            cmds.append(cur)
        elif cur is not None:
            cur[1].append(line)
    for c in cmds:  # trailing blank lines are not output
        while c[1] and not c[1][-1].strip():
            c[1].pop()
    return cmds


def same_token(g, w, rtol, atol):
    if g == w:
        return True
    if NUM.match(g) and NUM.match(w):
        a, b = float(g), float(w)
        if math.isinf(a) or math.isinf(b) or math.isnan(a) or math.isnan(b):
            return False
        return abs(a - b) <= rtol * abs(b) + atol
    return False


def same_line(g, w, rtol, atol):
    gt, wt = g.split(), w.split()
    return len(gt) == len(wt) and all(same_token(x, y, rtol, atol) for x, y in zip(gt, wt))


def match(got, want, rtol, atol):
    """got, want: lists of lines; '...' in want matches any lines; returns None or a message"""
    got = [g for g in got]
    while got and not got[-1].strip():
        got.pop()

    def rec(i, j):
        if j == len(want):
            return i == len(got)
        if want[j].strip() == '...':
            return any(rec(k, j + 1) for k in range(i, len(got) + 1))
        return i < len(got) and same_line(got[i], want[j], rtol, atol) and rec(i + 1, j + 1)

    if rec(0, 0):
        return None
    for k, w in enumerate(want):  # the first differing line, for the message
        if w.strip() == '...':
            break
        if k >= len(got):
            return 'output ends before expected line %d %r' % (k + 1, w)
        if not same_line(got[k], w, rtol, atol):
            return 'line %d: got %r want %r (rtol %g atol %g)' % (k + 1, got[k], w, rtol, atol)
    return 'got %d lines %r, want %d' % (len(got), got[:4], len(want))


def run_block(cmds, prog):
    """run the commands of one block in one shell; their outputs (by index) and the tail"""
    mark = '@@doctest-%d@@' % os.getpid()
    script = ''
    for k, (cmd, _) in enumerate(cmds):
        if prog:
            cmd = re.sub(r'(?<![\w/.-])bin/immix\b', prog, cmd)
        script += '%s\nprintf "\\n%s %d\\n"\n' % (cmd, mark, k)
    env = dict(os.environ, LC_ALL='C', OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    r = subprocess.run(['/bin/sh', '-c', script + 'exit 0\n'], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
    parts, cur = {}, []
    for line in r.stdout.split('\n'):
        m = re.match(re.escape(mark) + r' (\d+)$', line)
        if m:
            if cur and cur[-1] == '':
                cur.pop()
            parts[int(m.group(1))] = cur
            cur = []
        else:
            cur.append(line)
    return parts, cur


def main(argv):
    verbose = '-v' in argv
    prog = None
    docs = []
    args = iter(a for a in argv if a != '-v')
    for a in args:
        if a == '--bin':
            prog = next(args)
        else:
            docs.append(a)
    npass = nfail = nskip = 0
    jobs = []  # (where, commands, rtol, atol) of the blocks to run
    os.makedirs(os.path.join(ROOT, 'build/guide'), exist_ok=True)  # where the blocks write
    for doc in docs:
        for lineno, info, body in blocks(doc):
            words = info.split()
            lang = words[0] if words else ''
            opts = options(info)
            where = '%s:%d' % (doc, lineno)
            if 'file' in opts:  # written now: every file exists before any block runs
                path = opts['file']
                if not path.startswith('build/guide/') or '..' in path:
                    print('FAIL %s: file=%s is not under build/guide/' % (where, path))
                    nfail += 1
                    continue
                os.makedirs(os.path.join(ROOT, os.path.dirname(path)), exist_ok=True)
                with open(os.path.join(ROOT, path), 'w') as f:
                    f.write('\n'.join(body) + '\n')
                continue
            if lang in ('sh', 'bash', 'shell') and any(l.startswith('$ ') for l in body):
                print('FAIL %s: a %s block with "$ " commands (say console to run it, console norun to show it)' % (where, lang))
                nfail += 1
                continue
            if lang != 'console':
                continue
            cmds = commands(body)
            if 'norun' in opts:
                nskip += len(cmds)
                continue
            if not cmds:
                print('FAIL %s: a console block without a "$ " command' % where)
                nfail += 1
                continue
            jobs.append((where, cmds, float(opts.get('rtol', 0)), float(opts.get('atol', 0))))
    # blocks are independent of each other (one shell each; the files they share are written
    # above): two at a time, reported in order
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = [pool.submit(run_block, cmds, prog) for _, cmds, _, _ in jobs]
        for (where, cmds, rtol, atol), fut in zip(jobs, results):
            parts, tail = fut.result()
            for k, (cmd, want) in enumerate(cmds):
                label = '%s: $ %s' % (where, cmd.split('\n')[0][:90])
                if k not in parts:
                    print('FAIL %s: the block stopped before this command: %r' % (label, tail[-5:]))
                    nfail += 1
                    continue
                msg = match(parts[k], want, rtol, atol)
                if msg is None:
                    npass += 1
                    print('PASS %s' % label)
                else:
                    nfail += 1
                    print('FAIL %s: %s' % (label, msg))
                    if verbose:
                        print('\n'.join('  | ' + l for l in parts[k]))
    print('doctest: %d commands not run (norun)' % nskip)
    print('%d passed, %d failed' % (npass, nfail))
    return 1 if nfail else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
