#!/usr/bin/env python3
"""Checks that every include in the tree keeps DESIGN.md's layers.

usage: check_layers.py [SOURCE_DIR]      (default: the folder above this script's)

The modules and their order are the list in src/CMakeLists.txt's foreach; what each module declares
is the tauwalk::<x> entries of DEPENDS and PRIVATE_DEPENDS in its tauwalk_module(...) call in
src/<m>/CMakeLists.txt. Rules:

- a module declares only modules that come before it in that order;
- include/tauwalk/<m>/ and src/<m>/ include "tauwalk/<x>/..." only for x == m or x declared by m;
- src/<m>/ includes the private "<x>/..." headers of its own module alone (never another's);
- a test source in tests/<d>/ includes the public headers of the modules its test target links
  (tauwalk_test(... DEPENDS ...) in tests/<d>/CMakeLists.txt, with what those declare publicly),
  and otherwise only test helpers under tests/ (and, for the CLI tests, the CLI's own headers);
- apps/ and bench/ include public headers (tauwalk/...), their own files and the bench library's
  headers (bench/support/...) alone.

Prints one line per violation, `file:line: <who> includes <x>, which it does not declare` (or what
else is wrong), and exits 1 when there is any. Python 3 alone, no packages.
"""
import os
import re
import sys

INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')
SOURCE_EXTS = ('.h', '.hh', '.hpp', '.cc', '.cpp', '.cxx', '.inl')


def strip_cmake_comments(text):
    return '\n'.join(line.split('#', 1)[0] for line in text.splitlines())


def cmake_calls(path, function):
    """Yields (line, [arguments]) for each call of `function` in a CMake file."""
    text = open(path, encoding='utf-8').read()
    clean = strip_cmake_comments(text)
    for match in re.finditer(r'\b' + re.escape(function) + r'\s*\(([^)]*)\)', clean):
        line = clean.count('\n', 0, match.start()) + 1
        yield line, match.group(1).split()


def keyword_values(args, keyword, keywords):
    """The arguments after `keyword` up to the next keyword."""
    values, inside = [], False
    for arg in args:
        if arg in keywords:
            inside = arg == keyword
        elif inside:
            values.append(arg)
    return values


def tauwalk_targets(values):
    return [v.split('::', 1)[1] for v in values if v.startswith('tauwalk::')]


def includes(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        for number, line in enumerate(f, 1):
            match = INCLUDE_RE.match(line)
            if match:
                yield number, match.group(1), match.group(2)


def sources_under(folder):
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if d not in ('node_modules', 'build'))
        for name in sorted(filenames):
            if name.endswith(SOURCE_EXTS):
                yield os.path.join(dirpath, name)


class Checker:
    def __init__(self, root):
        self.root = root
        self.violations = []
        self.order = self.read_order()
        self.public, self.private, self.decl_line = {}, {}, {}
        for m in self.order:
            self.read_module(m)

    def rel(self, path):
        return os.path.relpath(path, self.root)

    def report(self, path, line, text):
        self.violations.append(f'{self.rel(path)}:{line}: {text}')

    def read_order(self):
        text = strip_cmake_comments(open(os.path.join(self.root, 'src', 'CMakeLists.txt')).read())
        match = re.search(r'foreach\s*\(\s*\w+\s+([^)]*)\)', text)
        if not match:
            sys.exit('check_layers: no foreach(module ...) in src/CMakeLists.txt')
        return match.group(1).split()

    def read_module(self, m):
        path = os.path.join(self.root, 'src', m, 'CMakeLists.txt')
        calls = list(cmake_calls(path, 'tauwalk_module'))
        if not calls:
            self.report(path, 1, f'{m} has no tauwalk_module(...) call')
            self.public[m], self.private[m] = [], []
            return
        line, args = calls[0]
        keywords = ('SOURCES', 'DEPENDS', 'PRIVATE_DEPENDS')
        self.public[m] = tauwalk_targets(keyword_values(args, 'DEPENDS', keywords))
        self.private[m] = tauwalk_targets(keyword_values(args, 'PRIVATE_DEPENDS', keywords))
        self.decl_line[m] = (path, line)

    def declared(self, m):
        return set(self.public.get(m, [])) | set(self.private.get(m, []))

    def public_closure(self, modules):
        """The modules reached from `modules` through what each declares publicly."""
        seen, todo = set(), list(modules)
        while todo:
            m = todo.pop()
            if m in seen:
                continue
            seen.add(m)
            todo.extend(self.public.get(m, []))
        return seen

    def check_order(self):
        for m in self.order:
            path, line = self.decl_line.get(m, (None, 0))
            for x in sorted(self.declared(m)):
                if x not in self.order:
                    self.report(path, line, f'{m} declares {x}, which is not a module')
                elif self.order.index(x) >= self.order.index(m):
                    self.report(path, line,
                                f'{m} declares {x}, which comes after it in src/CMakeLists.txt')

    def check_modules(self):
        for m in self.order:
            allowed = self.declared(m) | {m}
            folders = [os.path.join(self.root, 'include', 'tauwalk', m), os.path.join(self.root, 'src', m)]
            for folder in folders:
                for path in sources_under(folder):
                    for line, _, name in includes(path):
                        parts = name.split('/')
                        if parts[0] == 'tauwalk' and len(parts) > 2:
                            if parts[1] not in self.order:
                                self.report(path, line, f'{m} includes "{name}", which is no '
                                                        f'module\'s public header')
                            elif parts[1] not in allowed:
                                self.report(path, line,
                                            f'{m} includes {parts[1]}, which it does not declare')
                        elif len(parts) > 1 and parts[0] in self.order and parts[0] != m:
                            self.report(path, line, f'{m} includes {parts[0]}\'s private header '
                                                    f'"{name}", which no other module may')

    def test_targets(self, folder):
        """{source path: set of linked modules} for the tauwalk_test calls of a tests folder."""
        path = os.path.join(folder, 'CMakeLists.txt')
        per_source = {}
        if not os.path.exists(path):
            return per_source
        keywords = ('SOURCES', 'DEPENDS')
        for _, args in cmake_calls(path, 'tauwalk_test'):
            linked = tauwalk_targets(keyword_values(args, 'DEPENDS', keywords))
            modules = set(self.order) if 'tauwalk' in linked else self.public_closure(linked)
            for source in keyword_values(args, 'SOURCES', keywords):
                if '$' in source:
                    continue
                full = os.path.normpath(os.path.join(folder, source))
                per_source.setdefault(full, []).append(modules)
        return per_source

    def check_tests(self):
        tests = os.path.join(self.root, 'tests')
        apps_dir = os.path.join(self.root, 'apps', 'tauwalk')
        for entry in sorted(os.listdir(tests)):
            folder = os.path.join(tests, entry)
            if not os.path.isdir(folder):
                continue
            per_source = self.test_targets(folder)
            # A header of the folder may be used by any of its targets: the union of what they link.
            folder_union = set().union(*[s for v in per_source.values() for s in v]) if per_source \
                else set(self.order)
            for path in sources_under(folder):
                link_sets = per_source.get(os.path.normpath(path), [folder_union])
                for line, _, name in includes(path):
                    parts = name.split('/')
                    if parts[0] == 'tauwalk' and len(parts) > 2 and parts[1] in self.order:
                        for modules in link_sets:
                            if parts[1] not in modules:
                                self.report(path, line, f'tests/{entry} includes {parts[1]}, which '
                                                        f'its test target does not link')
                                break
                    elif len(parts) > 1 and name.endswith(SOURCE_EXTS):
                        candidates = [os.path.join(tests, name), os.path.join(os.path.dirname(path), name)]
                        if entry == 'cli':
                            candidates.append(os.path.join(apps_dir, name))
                        if not any(os.path.exists(c) for c in candidates):
                            if parts[0] in self.order and os.path.exists(
                                    os.path.join(self.root, 'src', name)):
                                self.report(path, line, f'tests/{entry} includes {parts[0]}\'s '
                                                        f'private header "{name}"')

    def check_outer(self, top):
        """apps/ and bench/: public headers and their own files alone."""
        base = os.path.join(self.root, top)
        if not os.path.isdir(base):
            return
        for path in sources_under(base):
            for line, bracket, name in includes(path):
                parts = name.split('/')
                if parts[0] == 'tauwalk':
                    if len(parts) > 2 and parts[1] not in self.order:
                        self.report(path, line, f'{top} includes "{name}", which is no module\'s '
                                                f'public header')
                    continue
                if bracket == '<':
                    continue
                own = os.path.join(os.path.dirname(path), name)
                # The bench library (bench/support, tauwalk::bench_support), which the CLI's
                # `tauwalk bench` links, is included by its path from the root.
                bench_library = name.startswith('bench/support/') and os.path.exists(
                    os.path.join(self.root, name))
                if not os.path.exists(own) and not bench_library:
                    self.report(path, line, f'{top} includes "{name}", which is neither a public '
                                            f'header (tauwalk/...) nor its own')

    def run(self):
        self.check_order()
        self.check_modules()
        self.check_tests()
        self.check_outer('apps')
        self.check_outer('bench')
        for v in self.violations:
            print(v)
        if self.violations:
            print(f'check_layers: {len(self.violations)} violation(s) of the layers '
                  f'(modules in order: {" ".join(self.order)})')
            return 1
        print(f'check_layers: ok ({len(self.order)} modules, in order: {" ".join(self.order)})')
        return 0


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return Checker(os.path.abspath(root)).run()


if __name__ == '__main__':
    sys.exit(main())
