#!/usr/bin/env python3
"""Where a kernel's instructions go (bench/RESULTS.md, "Where the rest goes").

Per-instruction Ir of one function from two callgrind files of
`bench_kernels --calls CASE N` and `... 2N` (valgrind --tool=callgrind
--dump-instr=yes; the difference cancels start-up), per call, joined by
address with objdump -d of the binary and binned by mnemonic and operands.
Without EXACT_FN it lists the functions whose name contains FN_SUBSTRING
with their instructions per call; with it, also the categories (-v: every
instruction). The bins are a first cut: guards, the finite check and sign()
share `compare`, `branch` and `int/set/cvt` and are told apart by reading
the -v listing against the generated source.

usage: callgrind_categories.py OUT_N,OUT_2N BINARY FN_SUBSTRING N [EXACT_FN] [-v]"""
import re, subprocess, sys, collections
out, binary, fnsub, ncalls = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
def parse(out):
  names = {}
  costs = collections.defaultdict(lambda: collections.Counter())  # fn -> addr -> Ir
  cur = None; last = 0; skip = False
  positions = ['line']
  for ln in open(out):
      ln = ln.rstrip('\n')
      if ln.startswith('positions:'): positions = ln.split()[1:]; continue
      m = re.match(r'^cfn=\((\d+)\)(?: (.*))?$', ln)
      if m:
          if m.group(2): names[m.group(1)] = m.group(2)
          continue
      m = re.match(r'^(fn)=\((\d+)\)(?: (.*))?$', ln)
      if m:
          if m.group(3): names[m.group(2)] = m.group(3)
          cur = names[m.group(2)]; continue
      if ln.startswith('calls='): skip = True; continue
      if ln and (ln[0].isdigit() or ln[0] in '+-*'):
          f = ln.split()
          a = f[0]
          if a.startswith('0x'): addr = int(a, 16)
          elif a[0] == '+': addr = last + int(a[1:], 0)
          elif a[0] == '-': addr = last - int(a[1:], 0)
          elif a == '*': addr = last
          else: addr = int(a, 0)
          last = addr
          if skip: skip = False; continue
          ir = int(f[len(positions)]) if len(f) > len(positions) else 0
          costs[cur][addr] += ir
          continue
      if ln.startswith(('cfn=', 'cfi=', 'cob=')): continue
  return costs
fa, fb = out.split(',')
A = parse(fa); B = parse(fb)
costs = collections.defaultdict(lambda: collections.Counter())
for k in B:
    for a in B[k]: costs[k][a] = B[k][a] - A.get(k, {}).get(a, 0)
fns = [k for k in costs if fnsub in k]
for k in sorted(fns, key=lambda k: -sum(costs[k].values())): print('%-100s %10.1f' % (k[:100], sum(costs[k].values()) / ncalls))
# --- disassembly of the first matching function, with categories ---
if len(sys.argv) < 6: sys.exit(0)
target = fns[0] if len(fns) == 1 else sys.argv[5]
c = costs[target]
dis = subprocess.run(['objdump', '-d', '-C', '--no-show-raw-insn', binary], capture_output=True, text=True).stdout
want = target.split('\'')[0]
block = None; lines = []
for ln in dis.splitlines():
    m = re.match(r'^([0-9a-f]+) <(.*)>:$', ln)
    if m:
        if block is not None: break
        if m.group(2) == want: block = int(m.group(1), 16)
        continue
    if block is not None and ln.strip():
        m = re.match(r'^\s*([0-9a-f]+):\s*(\S+)\s*(.*)$', ln)
        if m: lines.append((int(m.group(1), 16), m.group(2), m.group(3)))
if block is None: sys.exit('function not found in objdump: ' + want)
off = min(a for a in c if c[a] != 0) - block
arith = {'addsd','subsd','mulsd','divsd','sqrtsd'}
packed = {'addpd','subpd','mulpd','divpd','sqrtpd','haddpd'}
cat = collections.Counter(); cnt = collections.Counter()
def category(mn, ops):
    mem = '(' in ops
    parts = ops.split(',')
    if mn in arith: return 'arith' + ('+load(mem operand)' if mem else '')
    if mn in packed: return 'arith packed' + ('+load' if mem else '')
    if mn in ('xorpd','andpd','andnpd','orpd','xorps','andps','pxor'): return 'sign/abs/zero bit ops'
    if mn.startswith('ucomis') or mn.startswith('comis') or mn.startswith('cmp'): return 'compare'
    if mn.startswith('j'): return 'branch'
    if mn.startswith('set') or mn.startswith('cvt') or mn in ('movzbl','movzx','sub','subl','movsbl'): return 'int/set/cvt'
    if mn in ('call','ret','push','pop','endbr64','leave') or mn.startswith('call') or mn.startswith('ret'): return 'call/ret/push/pop'
    if mn.startswith('mov') or mn.startswith('unpck') or mn.startswith('shuf') or mn.startswith('lea'):
        if not mem: return 'reg-reg move/shuffle'
        src, dst = parts[0], parts[-1]
        if '(' in dst:
            return 'store spill (stack)' if '%rsp' in dst or '%rbp' in dst else 'store output'
        return 'reload (stack)' if '%rsp' in src or '%rbp' in src else 'load ' + re.sub(r'.*\((%[a-z0-9]+).*', r'\1', src)
    return 'other:' + mn
total = 0
for a, mn, ops in lines:
    ir = c.get(a + off, 0) / ncalls
    k = category(mn, ops)
    cat[k] += ir; total += ir
    if '-v' in sys.argv: print('%8x %6.2f  %-10s %-50s %s' % (a, ir, mn, ops, k))
for k, v in sorted(cat.items(), key=lambda kv: -kv[1]): print('%-32s %7.1f' % (k, v))
print('%-32s %7.1f' % ('total', total))
