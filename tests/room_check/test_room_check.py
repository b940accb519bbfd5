#!/usr/bin/env python3
"""scripts/room_check.py on small fixture trees: what it must report and what it must not.
usage: test_room_check.py [path to room_check.py]   (exit 0 when every case passes)"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, '..', '..', 'scripts', 'room_check.py')
fails = 0


def cpp_function(name, lines, marker=False):
    """A C++ function whose body spans `lines` lines, braces included."""
    body = ['  int x = 0;'] * (lines - 2)
    head = ['// room-check: table'] if marker else []
    return '\n'.join(head + ['int %s(int a) {' % name] + body + ['}']) + '\n'


def js_function(name, lines):
    body = ['    x += 1;'] * (lines - 2)
    return '\n'.join(['  function %s(x) {' % name] + body + ['  }']) + '\n'


def run(files, *args):
    with tempfile.TemporaryDirectory() as root:
        for rel, text in files.items():
            path = os.path.join(root, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, 'w') as f:
                f.write(text)
        p = subprocess.run([sys.executable, SCRIPT, '--root', root] + list(args), capture_output=True, text=True)
        return p.returncode, p.stdout


def check(name, ok, out=''):
    global fails
    print(('ok    ' if ok else 'FAIL  ') + name)
    if not ok:
        fails += 1
        print(out)


# C++: 61 lines is over the bound, 60 is not.
rc, out = run({'src/core/a.cpp': cpp_function('sixtyOne', 61) + cpp_function('sixty', 60)})
check('C++: a 61-line function is reported', rc == 1 and 'function sixtyOne: 61 lines' in out, out)
check('C++: a 60-line function is not', 'sixty:' not in out, out)

# Qualified names, const methods, initializer lists, lambdas.
text = ('namespace sumyeon {\nclass A {\n public:\n  A() : x_(1) {\n' + '    x_ = 2;\n' * 59 + '  }\n'
        '  int get() const {\n' + '    return x_;\n' * 59 + '  }\n  int x_;\n};\n'
        'void f() {\n  auto l = [&](int k) {\n' + '    (void)k;\n' * 60 + '  };\n}\n}  // namespace sumyeon\n')
rc, out = run({'src/a.h': text})
check('C++: a 61-line constructor with an initializer list is reported', 'function A: 61 lines' in out, out)
check('C++: a 61-line const method is reported', 'function get: 61 lines' in out, out)
check('C++: a 62-line lambda is reported, and the function around it', '(lambda): 62 lines' in out and
      'function f: 64 lines' in out, out)
check('C++: a namespace or class is no function', 'sumyeon' not in out.replace('src/a.h', '') and
      'function class' not in out, out)

# Control blocks, namespaces, initializers and braces in comments and strings are not functions.
text = ('namespace x {\nconst int table[] = {\n' + '  1,\n' * 70 + '};\n'
        'int g(int a) {\n  if (a) {\n' + '    a++;\n' * 30 + '  }\n  for (;;) {\n    break;\n  }\n'
        '  const char* s = "{ { {";  // } } }\n  /* {\n  { */\n  return a;\n}\n}  // namespace x\n')
rc, out = run({'src/b.cpp': text})
check('C++: tables, control blocks, strings and comments are not counted', rc == 0, out)

# The table marker.
rc, out = run({'src/c.cpp': cpp_function('table', 80, marker=True) + cpp_function('logic', 80)})
check('marked table exempt, unmarked function reported', 'table:' not in out and 'function logic: 80' in out, out)

# JavaScript: functions, methods, arrows; the module wrapper is not counted; literals ignored.
js = ("(function (global) {\n  'use strict';\n" + js_function('sixtyOne', 61) + js_function('sixty', 60) +
      '  class P {\n    method(a) {\n' + '      a++;\n' * 59 + '    }\n  }\n'
      '  const arrow = (a) => {\n' + '    a++;\n' * 59 + '  };\n'
      "  const t = `${'{'} {{ ${1 + 1}`;\n  const r = /[{]}/g;\n  const q = '}';\n"
      '})(window);\n')
rc, out = run({'web/a.js': js})
check('JS: a 61-line function is reported', 'function sixtyOne: 61 lines' in out, out)
check('JS: a 60-line function is not', 'sixty:' not in out, out)
check('JS: a 61-line method is reported', 'function method: 61 lines' in out, out)
check('JS: a 61-line arrow function is reported', 'function arrow: 61 lines' in out, out)
check('JS: the module wrapper is not a function', 'function (lambda)' not in out and 'global' not in out, out)

# Files: 501 lines is over, 500 is not; scripts/ of any kind; shaders.
rc, out = run({'src/big.cpp': '//\n' * 501, 'src/ok.cpp': '//\n' * 500, 'scripts/tool.py': '#\n' * 501,
               'shaders/s.glsl': 'void main() {\n' + '  x;\n' * 60 + '}\n'})
check('a 501-line file is reported', 'src/big.cpp: file: 501 lines' in out, out)
check('a 500-line file is not', 'src/ok.cpp' not in out, out)
check('scripts/ files are checked', 'scripts/tool.py: file: 501 lines' in out, out)
check('GLSL functions are checked', 'shaders/s.glsl: function main: 62 lines' in out, out)

# --allow: an allowed file passes (listed as allowed); an allowed file with nothing over fails.
files = {'src/big.cpp': '//\n' * 501, 'src/ok.cpp': '//\n'}
rc, out = run(files, '--allow', 'src/big.cpp')
check('--allow: an allowed file passes and is listed', rc == 0 and 'allowed' in out and 'src/big.cpp' in out, out)
rc, out = run(files, '--allow', 'src/big.cpp', '--allow', 'src/ok.cpp')
check('--allow: a file now within the bounds fails the check', rc == 1 and 'remove from --allow' in out, out)

print('%d failed' % fails)
sys.exit(1 if fails else 0)
