#!/usr/bin/env python3
# Import circles among the files of src/: an edge A -> B when A's `use` lines (re-exports too) or
# its inline crate::/super:: paths name module B, whose file is B. Test modules are left out. A
# circle is a strongly connected set of more than one file; any circle fails. Usage:
#   python3 .ci/import-circles.py src
import os, re, sys, collections
root = sys.argv[1]
files = {}
for d, _, fs in os.walk(root):
    for f in fs:
        if f.endswith('.rs'):
            p = os.path.join(d, f)
            rel = os.path.relpath(p, root)
            parts = rel[:-3].split('/')
            if parts[-1] in ('mod', 'lib', 'main'):
                parts = parts[:-1]
            files['::'.join(parts)] = p
def strip_tests(text):
    i = text.find('#[cfg(test)]\nmod tests')
    return text if i < 0 else text[:i]
def resolve(cur, path):
    segs = path.split('::')
    if segs[0] == 'crate': base, segs = [], segs[1:]
    elif segs[0] == 'super':
        base = cur.split('::') if cur else []
        while segs and segs[0] == 'super':
            base = base[:-1]; segs = segs[1:]
    elif segs[0] == 'self': base, segs = (cur.split('::') if cur else []), segs[1:]
    else:
        # A path from a child module of the current one (2018 paths), or from an extern crate.
        child = (cur + '::' if cur else '') + segs[0]
        if child not in files: return None
        base = cur.split('::') if cur else []
    # longest prefix that is a module file
    for n in range(len(segs), -1, -1):
        m = '::'.join(base + segs[:n])
        if m in files: return m
    return None
edges = collections.defaultdict(set)
for mod, p in files.items():
    text = strip_tests(open(p).read())
    text = re.sub(r'//[^\n]*', '', text)
    # expand use trees roughly: collect every path-like token starting with crate/super/self
    for m in re.finditer(r'(?m)^\s*(?:pub(?:\([a-z]+\))?\s+)?use\s+([^;]+);', text):
        tree = re.sub(r'\s+', '', m.group(1))
        def expand(prefix, t):
            if '{' not in t: return [prefix + t]
            i = t.index('{'); head = prefix + t[:i]; body = t[i+1:t.rindex('}')]
            out, depth, cur = [], 0, ''
            for ch in body:
                if ch == ',' and depth == 0: out.append(cur); cur = ''; continue
                depth += ch == '{'; depth -= ch == '}'; cur += ch
            if cur: out.append(cur)
            res = []
            for o in out: res += expand(head, o)
            return res
        for path in expand('', tree):
            path = path.split(' as ')[0]
            if path.endswith('::self'): path = path[:-6]
            if path.endswith('::*'): path = path[:-3]
            r = resolve(mod, path)
            if r is not None and r != mod: edges[mod].add(r)
    for m in re.finditer(r'(?<![A-Za-z_0-9:])((?:[a-z_][a-z_0-9]*)(?:::[A-Za-z_][A-Za-z_0-9]*)+)', text):
        r = resolve(mod, m.group(1))
        if r is not None and r != mod: edges[mod].add(r)
# Tarjan
index, low, stack, on, sccs, n = {}, {}, [], set(), [], [0]
def strong(v):
    index[v] = low[v] = n[0]; n[0] += 1; stack.append(v); on.add(v)
    for w in edges[v]:
        if w not in index: strong(w); low[v] = min(low[v], low[w])
        elif w in on: low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v: break
        if len(comp) > 1: sccs.append(sorted(comp))
sys.setrecursionlimit(10000)
for v in list(files):
    if v not in index: strong(v)
print(f"{len(files)} files, {sum(len(e) for e in edges.values())} edges, {len(sccs)} circles")
for c in sccs: print("  circle:", ", ".join(c or ['<crate root>']))
sys.exit(1 if sccs else 0)
