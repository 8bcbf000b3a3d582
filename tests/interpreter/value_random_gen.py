#!/usr/bin/env python3
"""Generates the random case files of value_oracle_test.cpp (deterministic for a seed):
  value_random_gen.py ops 1 400      > value_random_cases.scad
  value_random_gen.py matrix 1 300   > value_random_matrix_cases.scad
  value_random_gen.py builtin 1 300 | grep -v "version_num(." > builtin_random_cases.scad
  value_random_gen.py print 1 300    > value_random_print_cases.scad
(each committed file also starts with a one-line comment). Their expected output comes from
openscad 2021.01 (see CMakeLists.txt). version_num() with arguments is filtered out: openscad
reads garbage for non-number entries there."""
import random
import sys


def mode_ops(count):
    def num():
        return random.choice(['0','1','-1','2','0.5','-2.5','3','1/0','-1/0','0/0','1e6','-0','7','1e-7'])
    def scalar():
        r=random.random()
        if r<0.45: return num()
        if r<0.6: return random.choice(['"a"','"b"','""','"ab"','"é"'])
        if r<0.7: return random.choice(['true','false'])
        if r<0.78: return 'undef'
        if r<0.86: return random.choice(['[0:1:2]','[0:2]','[1:-1:0]'])
        return vec(1)
    def vec(d):
        n=random.choice([0,1,2,2,3,3])
        if d>2: return '['+', '.join(num() for _ in range(n))+']'
        kind=random.random()
        if kind<0.5: return '['+', '.join(num() for _ in range(n))+']'
        if kind<0.8:
            m=random.choice([1,2,3])
            return '['+', '.join('['+', '.join(num() for _ in range(m))+']' for _ in range(n))+']'
        return '['+', '.join(val(d+1) for _ in range(n))+']'
    def val(d=0):
        return vec(d) if random.random()<0.4 else scalar()
    ops=['+','-','*','/','%','^','<','<=','>','>=','==','!=','&&','||']
    lines=[]
    for i in range(int(count)):
        items=[]
        for k in range(4):
            r=random.random()
            if r<0.8: items.append('(%s) %s (%s)'%(val(),random.choice(ops),val()))
            elif r<0.9: items.append('%s(%s)'%(random.choice(['-','!']),val()))
            else: items.append('(%s)[%s]'%(val(), random.choice(['0','1','2','-1','1.5','"a"','true','undef'])))
        lines.append('echo(%s);'%', '.join(items))
    print('\n'.join(lines))


def mode_matrix(count):
    def el():
        return random.choice(['1','2','-1','0.5','0','3','"a"','undef','[1]','[1, 2]','true','[]','1/0'] + ['1','2','3','4']*4)
    def row(n):
        return '['+', '.join(el() for _ in range(n))+']'
    def mat():
        r=random.choice([1,2,3]); c=random.choice([0,1,2,3])
        rows=[]
        for i in range(r):
            x=random.random()
            if x<0.8: rows.append(row(c))
            elif x<0.9: rows.append(row(random.choice([0,1,2,3])))
            else: rows.append(el())
        return '['+', '.join(rows)+']'
    def vec():
        return row(random.choice([0,1,2,3]))
    lines=[]
    for i in range(int(count)):
        items=[]
        for k in range(3):
            a=random.choice([mat,vec])(); b=random.choice([mat,vec])()
            op=random.choice(['*','*','*','<','>=','+'])
            items.append('%s %s %s'%(a,op,b))
        lines.append('echo(%s);'%', '.join(items))
    print('\n'.join(lines))


def mode_builtin(count):
    def num():
        return random.choice(['0','1','-1','2','0.5','-2.5','3','1/0','-1/0','0/0','1e6','-0','7','30','45','60','90','180','-90','0.25','1.5','2.5','-0.5','10','100'])
    def s():
        return random.choice(['"a"','"b"','""','"ab"','"é"','"abc"','"aba"','"€x"','"hello"'])
    def scalar():
        r=random.random()
        if r<0.55: return num()
        if r<0.7: return s()
        if r<0.75: return random.choice(['true','false'])
        if r<0.8: return 'undef'
        if r<0.85: return random.choice(['[0:1:2]','[0:2]','[65:70]','[1:-1:0]'])
        return vec(1)
    def vec(d):
        n=random.choice([0,1,2,3,3,4])
        kind=random.random()
        if d>2 or kind<0.45: return '['+', '.join(num() for _ in range(n))+']'
        if kind<0.6: return '['+', '.join(s() for _ in range(n))+']'
        if kind<0.85:
            m=random.choice([1,2,2,3])
            return '['+', '.join('['+', '.join(random.choice([num(),num(),s()]) for _ in range(m))+']' for _ in range(n))+']'
        return '['+', '.join(val(d+1) for _ in range(n))+']'
    def val(d=0):
        return vec(d) if random.random()<0.4 else scalar()
    fns={'abs':1,'sign':1,'sin':1,'cos':1,'tan':1,'asin':1,'acos':1,'atan':1,'atan2':2,'floor':1,'ceil':1,'round':1,'sqrt':1,'pow':2,'exp':1,'ln':1,'log':2,
    'min':3,'max':3,'norm':1,'cross':2,'len':1,'concat':3,'lookup':2,'str':3,'chr':3,'ord':1,'search':3,'rands':4,'is_undef':1,'is_bool':1,'is_num':1,'is_string':1,'is_list':1,'is_function':1,'version':0,'version_num':0, 'norm':1}
    names=sorted(fns)
    lines=[]
    for i in range(int(count)):
        items=[]
        for k in range(4):
            f=random.choice(names)
            n=fns[f]
            r=random.random()
            if r<0.15: n=max(0,n+random.choice([-1,1,2]))
            elif f in ('min','max','concat','str','chr'): n=random.choice([1,1,2,3])
            elif f=='search': n=random.choice([2,2,3,4])
            elif f=='log': n=random.choice([1,2])
            args=[val() for _ in range(n)]
            if f=='rands' and len(args)>=4: args[3]=random.choice(['0','1','-1','2','0.5','-2.5','3','7','1e6','30'])
            if f=='rands' and len(args)==3: args.append('1')
            if f=='rands' and len(args)>=3: args[2]=random.choice(['0','1','2','3','-2','2.5'])
            if f=='lookup' and len(args)==2 and random.random()<0.7:
                args[1]='['+', '.join('[%s, %s]'%(num(),num()) for _ in range(random.choice([1,2,3,4])))+']'
            if f=='search' and random.random()<0.5 and len(args)>=2:
                args[1]='['+', '.join('[%s, %s]'%(random.choice([num(),s()]),random.choice([num(),s()])) for _ in range(random.choice([1,2,3,4])))+']'
            if random.random()<0.05 and args: args[0]='x = '+args[0]
            items.append('%s(%s)'%(f,', '.join(args)))
        lines.append('echo(%s);'%', '.join(items))
    print('\n'.join(lines))


def mode_print(count):
    def atom():
        return random.choice(['x','y','$fn','1','2.5','1e-7','123456789','0.1','"s"','"a\\"b"','true','false','undef','-1','f(x)','g()','v[0]','v.x','[]'])
    def e(d):
        if d>3: return atom()
        r=random.random()
        if r<0.3: return '%s %s %s'%(e(d+1),random.choice(['+','-','*','/','%','^','<','<=','>','>=','==','!=','&&','||']),e(d+1))
        if r<0.38: return '%s%s'%(random.choice(['-','!','+']),e(d+1))
        if r<0.45: return '(%s)'%e(d+1)
        if r<0.5: return '(%s ? %s : %s)'%(e(d+1),e(d+1),e(d+1))
        if r<0.55: return '[%s]'%', '.join(e(d+1) for _ in range(random.choice([0,1,2,3])))
        if r<0.6: return '[%s : %s]'%(e(d+1),e(d+1)) if random.random()<0.5 else '[%s : %s : %s]'%(e(d+1),e(d+1),e(d+1))
        if r<0.65: return '(let (a = %s) %s)'%(e(d+1),e(d+1))
        if r<0.7: return 'h(%s)'%', '.join(random.choice(['','b = '])+e(d+1) for _ in range(random.choice([0,1,2])))
        if r<0.74: return '[for (i = %s) %s]'%(e(d+1),lc(d+1))
        if r<0.77: return '(function(p, q = %s) %s)'%(e(d+1),e(d+1))
        if r<0.8: return '(assert(%s) %s)'%(e(d+1),e(d+1))
        if r<0.82: return '(echo(%s) %s)'%(e(d+1),e(d+1))
        if r<0.85: return '%s[%s]'%(atom(),e(d+1))
        return atom()
    def lc(d):
        r=random.random()
        if d>3 or r<0.4: return e(d+1)
        if r<0.55: return 'if (%s) %s'%(e(d+1),lc(d+1)) if random.random()<0.5 else 'if (%s) %s else %s'%(e(d+1),lc(d+1),lc(d+1))
        if r<0.7: return 'each %s'%e(d+1)
        if r<0.85: return 'let (b = %s) %s'%(e(d+1),lc(d+1))
        return 'for (j = %s) %s'%(e(d+1),lc(d+1))
    print('\n'.join('echo(function() %s);'%e(0) for _ in range(int(count))))


if __name__ == "__main__":
    random.seed(int(sys.argv[2]))
    globals()["mode_" + sys.argv[1]](int(sys.argv[3]))
