#!/usr/bin/env python3
"""Differential test of the parser against openscad (a tool, not part of ctest).

Mutates seed programs (tests/grammar/data/expressions.scad and a few statements) by deleting,
inserting and swapping tokens, runs `openscad -o x.echo` and grammar_parse_check on each, and
reports every input where the parser message lines (syntax errors, unterminated
strings/comments/include, missing include/use warnings) differ.

    tests/grammar/fuzz_compare.py BUILD/tests/grammar/grammar_parse_check [SEED] [COUNT]
"""
import os
import random
import subprocess
import sys
import tempfile

check = os.path.abspath(sys.argv[1])
random.seed(int(sys.argv[2]) if len(sys.argv) > 2 else 1)
count = int(sys.argv[3]) if len(sys.argv) > 3 else 200
here = os.path.dirname(os.path.abspath(__file__))
seeds = [l for l in open(os.path.join(here, 'data', 'expressions.scad')).read().split('\n')
         if l.startswith('echo')]
seeds += [
    'module m(a, b = 2) { cube(a); if (b) sphere(); else { cylinder(); } }',
    'function f(x) = x < 1 ? 1 : f(x - 1) * x;',
    'translate([1, 2, 3]) rotate(45) { cube(); *sphere(); !#%cylinder(); }',
    'for (i = [0:2], j = [1, 2]) if (i) echo(i) else echo(j);',
    'a = [for (i = 0; i < 3; i = i + 1) let (k = i) if (k) each [k] else k];',
    'x = let (a = 1) assert(a) echo(a) a + 1; { y = 2; } ;',
    'use <nofile.scad>\ninclude <nofile2.scad>\nz = "s\\n\\x41";',
    'module n() children(); n() { cube(); c = 3; }',
]
tokens = ['(', ')', '[', ']', '{', '}', ';', ',', '=', ':', '?', '+', '-', '*', '/', '%', '^',
          '!', '#', '<', '>', '<=', '==', '&&', '||', '.', 'if', 'else', 'for', 'let', 'each',
          'echo', 'assert', 'function', 'module', 'a', '1', '"s"', 'true', 'undef', '\n', ' ',
          'x(', ')(', '"', '/*', '*/', '//', '\\', '\r', 'include <', 'use <', '>', '1e', '.5',
          '$', '\x03', '\t', 'e3', '0x']
PREFIXES = ('ERROR: Parser', "Can't parse", "WARNING: Can't open")


def mutate(s):
    s = list(s)
    for _ in range(random.randint(1, 3)):
        if not s:
            break
        i = random.randrange(len(s))
        op = random.random()
        if op < 0.4:
            del s[i:i + random.randint(1, 3)]
        elif op < 0.8:
            s.insert(i, random.choice(tokens))
        else:
            j = random.randrange(len(s))
            s[i], s[j] = s[j], s[i]
    return ''.join(s)


def messages(text):
    return [l for l in text.split('\n') if l.startswith(PREFIXES)]


work = tempfile.mkdtemp()
os.chdir(work)
differences = 0
for k in range(count):
    text = mutate(random.choice(seeds)) + '\n'
    if random.random() < 0.3:
        text = mutate(random.choice(seeds)) + '\n' + text
    with open('f.scad', 'w') as f:
        f.write(text)
    if os.path.exists('o.echo'):
        os.remove('o.echo')
    subprocess.run(['openscad', '-o', 'o.echo', 'f.scad'], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    theirs = messages(open('o.echo', errors='replace').read()) if os.path.exists('o.echo') \
        else ['<openscad wrote nothing>']
    ours = messages(subprocess.run([check, 'f.scad'], capture_output=True, text=True,
                                   errors='replace').stdout)
    if ours != theirs:
        differences += 1
        print('DIFFERENCE on', repr(text)[:300], '\n  ours:  ', ours, '\n  theirs:', theirs)
print(count, 'inputs,', differences, 'differences')
sys.exit(1 if differences else 0)
