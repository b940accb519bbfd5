#!/usr/bin/env python3
"""Room check (issue 21 item 5): lists every source file over 500 lines and every function over
60 lines, and fails when one is found outside the --allow list.

Files checked: src/**/*.cpp, src/**/*.h, shaders/*.glsl, web/*.js, web/*.mjs and every file in
scripts/ (any kind; its length only unless it is one of the brace languages below).

A file's length is its number of lines (as `wc -l` counts them, plus a last unended line).

A function's length is counted in C++, GLSL and JavaScript (.cpp .h .glsl .js .mjs) by brace
matching, a simple heuristic and not a parser:
  - comments, string and character literals, JS template literals and JS regex literals are
    blanked first (their line breaks kept), so their braces do not count;
  - an opening brace `{` opens a function body when the code before it (back to the previous
    `;`, `{` or `}`) ends in `)` (a function or method, optionally followed by `const`,
    `noexcept`, `override`, `final`, `mutable`, `-> Type`, `: init(x)` lists and the like),
    in `]` (a C++ lambda without parameters) or in `=>` (a JS arrow function), and the `(...)`
    is not the condition of `if`, `for`, `while`, `switch`, `catch` or `with`;
  - its length is the lines from the one holding the opening brace to the one holding the
    matching closing brace, both included (a one-line function is 1). A function nested in
    another (a lambda, a JS closure) counts in its own length and in its parent's;
  - a JS module wrapper, a function expression at the file's top level opened as
    `(function ...) {` or `(() => {`, is not counted (the file bound covers it).

Tables are exempt: put a comment line `// room-check: table` (or `# room-check: table`) among
the lines just before a function, from the line before its header to the line of its opening
brace, and that function is not measured. Use it only for a function that is a table of data
(for example one entry a line of a parameter list), never for logic.

Usage:
  scripts/room_check.py [--root DIR] [--max-file N] [--max-function N] [--allow FILE ...]

--allow FILE (repeatable, a path relative to the root) lists a file whose findings are printed
as allowed and do not fail the check: files that another change is still to fix. An allowed file
that no longer has a finding fails the check too, so the list can only shrink: remove the entry
(tests/CMakeLists.txt, test `room_check`) once the file is fixed.

Exit status: 0 when every finding is allowed and every --allow entry still has one, else 1.
"""
import argparse
import os
import re
import sys

BRACE_EXTS = ('.cpp', '.h', '.glsl', '.js', '.mjs')
CONTROL = {'if', 'for', 'while', 'switch', 'catch', 'with'}
MARK = re.compile(r'(//|#)\s*room-check:\s*table\b')


def source_files(root):
    out = []
    src = os.path.join(root, 'src')
    for d, _, names in os.walk(src):
        for n in names:
            if n.endswith(('.cpp', '.h')):
                out.append(os.path.join(d, n))
    for folder, exts in (('shaders', ('.glsl',)), ('web', ('.js', '.mjs')), ('scripts', None)):
        p = os.path.join(root, folder)
        if not os.path.isdir(p):
            continue
        for n in os.listdir(p):
            f = os.path.join(p, n)
            if os.path.isfile(f) and (exts is None or n.endswith(exts)):
                out.append(f)
    return sorted(os.path.relpath(f, root).replace(os.sep, '/') for f in out)


REGEX_AFTER = '(,=:[!&|?{};+-*%<>~^'  # a JS `/` after one of these (or first) opens a regex


def keep_newlines(s):
    return ''.join('\n' if c == '\n' else ' ' for c in s)


def literal_end(text, i, quote):
    """Where the literal opened at text[i] by `quote` ends: the index of its closing quote, of a
    template's `${`, or of the line's end (an unclosed string or regex)."""
    n = len(text)
    j = i + 1
    in_class = False  # inside a regex's [...]
    while j < n:
        d = text[j]
        if d == '\\':
            j += 2
            continue
        if quote == '`':
            if d == '`' or (d == '$' and j + 1 < n and text[j + 1] == '{'):
                return j
        elif d == '\n':
            return j
        elif quote == '/' and d in '[]':
            in_class = d == '['
        elif d == quote and not in_class:
            return j
        j += 1
    return n


def blank(text, js):
    """The text with comments and literals replaced by spaces, line breaks kept."""
    out = []
    i, n = 0, len(text)
    last = ''     # the last significant character, to tell a JS regex from a division
    tmpl = []     # JS template literals nest: the brace depth at which each open `${` began
    depth = 0

    def literal_from(start, quote):
        """Blanks the literal (or the rest of a template) from start; returns where code resumes."""
        nonlocal depth, last
        j = literal_end(text, start, quote)
        if quote == '`' and j < n and text[j] == '$':  # `...${: the expression inside is code
            out.append(keep_newlines(text[i:j]) + '  ')
            depth += 1
            tmpl.append(depth)
            last = '{'
            return j + 2
        out.append(keep_newlines(text[i:j + 1]))
        last = 'a'
        return j + 1

    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ''
        if c == '/' and nxt and nxt in '/*':
            j = text.find('\n', i) if nxt == '/' else text.find('*/', i + 2)
            j = n if j < 0 else (j if nxt == '/' else j + 2)
            out.append(keep_newlines(text[i:j]))
            i = j
        elif c == '\'' and not js and i > 0 and text[i - 1].isalnum():
            out.append(c)  # a C++14 digit separator (1'000'000)
            i += 1
        elif c in '"\'' or (js and c == '`') or (js and c == '/' and (last == '' or last in REGEX_AFTER)):
            i = literal_from(i, c)
        elif js and c == '}' and tmpl and tmpl[-1] == depth:
            tmpl.pop()  # the end of a template literal's `${...}`: the literal goes on
            depth -= 1
            i = literal_from(i, '`')
        else:
            depth += (c == '{') - (c == '}')
            out.append(c)
            if not c.isspace():
                last = 'a' if (c.isalnum() or c in '_$') else c
            i += 1
    return ''.join(out)


def header_kind(head, js):
    """'function', 'wrapper' or None for the code before an opening brace."""
    h = head.rstrip()
    if js and h.endswith('=>'):
        return 'function'
    # strip trailing qualifiers: const, noexcept, override, -> Type, initializer lists ...
    m = re.search(r'\)\s*(?:(?:const|noexcept|override|final|mutable|volatile|&|&&)\s*)*'
                  r'(?:->\s*[\w:<>,\s*&]+)?$', h)
    if not m:
        m = re.search(r'\)\s*:\s*[\w:]+\s*(?:\(.*\)|\{.*\})\s*(?:,\s*[\w:]+\s*(?:\(.*\)|\{.*\})\s*)*$',
                      h, re.S)
        if not m:
            return 'function' if (not js and h.endswith(']')) else None
    close = m.start()
    # find the matching '('
    lvl = 0
    k = close
    while k >= 0:
        if h[k] == ')':
            lvl += 1
        elif h[k] == '(':
            lvl -= 1
            if lvl == 0:
                break
        k -= 1
    if k < 0:
        return None
    before = h[:k].rstrip()
    word = re.search(r'([A-Za-z_$][\w$]*)$', before)
    if word and word.group(1) in CONTROL:
        return None
    if word is None and not before.endswith((']', '>')):
        # `(x) {` with no name: a JS arrow is caught above; a C++ `(...)` then `{` with no name
        # is a cast or a call's brace-initializer, not a function
        if not js:
            return None
    return 'function'


def name_of(head):
    h = re.sub(r'\s+', ' ', head.strip())
    m = re.search(r'([~A-Za-z_][\w:~]*)\s*\([^()]*\)\s*(?:noexcept\s*)?:(?!:)', h)
    if m:  # a constructor with an initializer list
        return m.group(1)
    m = re.search(r'([~A-Za-z_$][\w$:~]*)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)[^()]*$', h)
    if m:
        return m.group(1)
    m = re.search(r'([A-Za-z_$][\w$]*)\s*[=:]\s*(?:async\s*)?(?:\([^()]*\)|[\w$]+)\s*=>$', h)
    if m:
        return m.group(1)
    return '(lambda)'


def functions(text, js):
    """(name, first line, last line, exempt) for every function found in the text."""
    code = blank(text, js)
    lines = text.split('\n')
    starts = [0]
    for ch_i, ch in enumerate(code):
        if ch == '\n':
            starts.append(ch_i + 1)

    def line_of(pos):
        lo, hi = 0, len(starts) - 1
        while lo < hi:
            mid = (lo + hi + 1) // 2
            if starts[mid] <= pos:
                lo = mid
            else:
                hi = mid - 1
        return lo  # 0-based

    found = []
    stack = []  # (kind, name, open position, exempt)
    seg_start = 0  # where the code before the current brace begins
    for pos, ch in enumerate(code):
        if ch == '{':
            head = code[seg_start:pos]
            kind = header_kind(head, js)
            if kind and js and not stack:
                hs = head.strip()
                if re.match(r'^\(\s*(?:async\s+)?(?:function\b|\([^()]*\)\s*=>|[\w$]+\s*=>)', hs):
                    kind = 'wrapper'
            exempt = False
            if kind == 'function':
                first = head.strip()
                hpos = seg_start + (len(head) - len(head.lstrip())) if first else pos
                a = max(0, line_of(hpos) - 1)
                b = line_of(pos)
                exempt = any(MARK.search(lines[k]) for k in range(a, b + 1) if k < len(lines))
            stack.append((kind, name_of(head) if kind == 'function' else '', pos, exempt))
            seg_start = pos + 1
        elif ch == '}':
            if stack:
                kind, name, opened, exempt = stack.pop()
                if kind == 'function':
                    found.append((name, line_of(opened) + 1, line_of(pos) + 1, exempt))
            seg_start = pos + 1
        elif ch == ';':
            seg_start = pos + 1
    return sorted(found, key=lambda f: f[1])


def line_count(text):
    return text.count('\n') + (0 if text.endswith('\n') or not text else 1)


def check(root, max_file, max_function):
    findings = {}  # file -> list of text lines
    for rel in source_files(root):
        try:
            with open(os.path.join(root, rel), encoding='utf-8') as f:
                text = f.read()
        except UnicodeDecodeError:
            continue
        items = []
        n = line_count(text)
        if n > max_file:
            items.append('file: %d lines (bound %d)' % (n, max_file))
        if rel.endswith(BRACE_EXTS):
            js = rel.endswith(('.js', '.mjs'))
            for name, a, b, exempt in functions(text, js):
                length = b - a + 1
                if length > max_function and not exempt:
                    items.append('function %s: %d lines (%d-%d, bound %d)'
                                 % (name, length, a, b, max_function))
        if items:
            findings[rel] = items
    return findings


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--root', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
    ap.add_argument('--max-file', type=int, default=500)
    ap.add_argument('--max-function', type=int, default=60)
    ap.add_argument('--allow', action='append', default=[], metavar='FILE')
    args = ap.parse_args(argv)
    root = os.path.abspath(args.root)
    findings = check(root, args.max_file, args.max_function)
    allowed = set(a.replace(os.sep, '/') for a in args.allow)
    bad = [f for f in findings if f not in allowed]
    ok = [f for f in findings if f in allowed]
    stale = sorted(a for a in allowed if a not in findings)
    for title, files in (('Over the bounds', bad), ('Over the bounds, allowed (--allow)', ok)):
        print('%s: %d file(s)' % (title, len(files)))
        for f in files:
            for item in findings[f]:
                print('  %s: %s' % (f, item))
    if stale:
        print('Allowed but now within the bounds (remove from --allow): %d file(s)' % len(stale))
        for f in stale:
            print('  ' + f)
    failed = bool(bad or stale)
    print('room check: %s' % ('FAILED' if failed else 'passed'))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
