#!/usr/bin/env python3
"""The layout rules of ompl_kef, checked on the source tree (ctest: layout_rules).

1. A library folder is one CMake target, one include prefix and one namespace: the public headers of FOLDER are
   FOLDER/include/ompl_kef/NAME/*, and every header and source of FOLDER declares namespace ompl_kef::NAME.
2. A library includes only its own headers (public, or private ones beside its sources) and the public headers of
   the libraries it is allowed to use (LIBRARIES below, the same graph as the CMake files); its CMakeLists.txt
   links only those and adds no other folder to its include path. Nothing in the tree includes a forwarding header
   of compat/, nor another library's private headers (apart from the declared kernel tests).
3. Names of shipped things (robots, planners, objectives, benchmark suites) and data-file paths are written only in
   the catalogue and the applications: no string literal of the libraries below the catalogue contains one.
Usage: check_layout.py SOURCE_DIR. Prints every violation, exits 1 if there is one."""
import os
import re
import sys

# name: (folder, libraries it may use)
LIBRARIES = {
    'util': ('util', []),
    'robots': ('robots', ['util']),
    'trajectory': ('ompl_kef/trajectory', ['util', 'robots']),
    'field': ('ompl_kef/field', ['util', 'robots']),
    'neural': ('ompl_kef/neural', ['util', 'robots', 'field']),
    'base': ('ompl_kef/base', ['util', 'robots', 'field']),
    'collision': ('collision', ['util', 'robots']),
    'planners': ('planners', ['util', 'robots', 'field', 'neural', 'base', 'collision']),
    'catalogue': ('catalogue', ['util', 'robots', 'trajectory', 'field', 'neural', 'base', 'collision', 'planners']),
}
# Files outside the libraries that may include a library's private header: the tests and the benchmark of the
# neural field's kernels, which are private by design.
PRIVATE_INCLUDE_EXCEPTIONS = {'tests/neural/test_query_kernels.cpp', 'benchmarks/bench_neural_field.cpp'}
# Names of shipped things and data paths, as they would appear inside a string literal.
# (The objective names "energy" and "length" are also common words and keys of file formats; a planner's own name,
# such as KEF's setName("KEF"), is its identity, not a lookup by name.)
SHIPPED_NAME = re.compile(r'franka|panda|planar2|RRTstar|BITstar|AITstar|PRMstar|FMTstar|KPIECE|'
                          r'_free$|_table$|_shelf$|_boxes$|_tabletop$|'
                          r'models/|robots/|meshes/|benchmarks/|\.kefnn|\.srdf$|\.urdf$')
STRING = re.compile(r'"((?:\\.|[^"\\\n])*)"')
COMMENT = re.compile(r'//[^\n]*|/\*.*?\*/', re.S)
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)


def sources(folder):
    for root, _, names in os.walk(folder):
        for n in sorted(names):
            if n.endswith(('.h', '.hxx', '.cpp')):
                yield os.path.join(root, n)


def strip_comments(text):
    return COMMENT.sub(lambda m: '\n' * m.group(0).count('\n'), text)


def check_library(src, name, folder, allowed, errors):
    base = os.path.join(src, folder)
    include_root = os.path.join(base, 'include')
    if os.path.isdir(include_root):
        for path in sources(include_root):
            rel = os.path.relpath(path, include_root)
            if not rel.startswith('ompl_kef/' + name + '/'):
                errors.append('%s: a public header of %s outside <ompl_kef/%s/...>' % (os.path.relpath(path, src),
                                                                                       name, name))
    for path in sources(base):
        rel = os.path.relpath(path, src)
        text = strip_comments(open(path, encoding='utf-8').read())
        namespaces = []
        for declared in re.findall(r'\bnamespace\s+([\w:]+)\s*\{', text):
            namespaces += declared.split('::')
        if 'ompl_kef' not in namespaces or name not in namespaces:
            errors.append('%s: does not declare namespace ompl_kef::%s' % (rel, name))
        for other in sorted(set(namespaces) & set(LIBRARIES)):
            if other != name and other not in allowed:
                errors.append('%s: declares namespace ompl_kef::%s, a library %s may not use' % (rel, other, name))
        for kind, inc in INCLUDE.findall(text):
            if kind == '"':
                if '/' in inc or not os.path.exists(os.path.join(os.path.dirname(path), inc)):
                    errors.append('%s: #include "%s": a private include must name a file beside it' % (rel, inc))
                continue
            m = re.match(r'ompl_kef/(\w+)/', inc)
            if not m:
                if inc.startswith('ompl_kef/'):
                    errors.append('%s: #include <%s>: not a library header (a forwarding header of compat/?)'
                                  % (rel, inc))
                continue
            target = m.group(1)
            if target not in LIBRARIES:
                errors.append('%s: #include <%s>: no library is named %s' % (rel, inc, target))
            elif target != name and target not in allowed:
                errors.append('%s: #include <%s>: %s may use only %s' % (rel, inc, name, ', '.join(allowed) or
                                                                      'no other library'))
            elif not os.path.exists(os.path.join(src, LIBRARIES[target][0], 'include', inc)):
                errors.append('%s: #include <%s>: no such public header of %s (a forwarding header of compat/?)'
                              % (rel, inc, target))
        if name != 'catalogue':
            for literal in STRING.findall(text):
                if SHIPPED_NAME.search(literal):
                    errors.append('%s: string "%s" names a shipped robot, planner, objective, suite or data file; '
                                  'those belong in the catalogue' % (rel, literal))
    check_cmake(src, name, folder, allowed, errors)


NOT_LIBRARIES = {'add_library', 'add_test', 'add_benchmark', 'add_fuzzer', 'header_check'}
# Targets above every library: a library that linked one would reach the catalogue through it.
UMBRELLAS = {'ompl_kef', 'compat', 'core'}


def check_cmake(src, name, folder, allowed, errors):
    path = os.path.join(src, folder, 'CMakeLists.txt')
    text = re.sub(r'#[^\n]*', '', open(path, encoding='utf-8').read())
    rel = os.path.relpath(path, src)
    if not re.search(r'ompl_kef_add_library\(\s*' + name + r'\b', text):
        errors.append('%s: does not define the library %s with ompl_kef_add_library()' % (rel, name))
    for used in sorted(set(re.findall(r'ompl_kef(?:::|_)(\w+)', text)) - NOT_LIBRARIES - {name}):
        if (used in LIBRARIES and used not in allowed) or used in UMBRELLAS:
            errors.append('%s: links ompl_kef::%s; %s may use only %s' % (rel, used, name, ', '.join(allowed)))
    for call in re.findall(r'\b(?:target_)?include_directories\(([^)]*)\)', text):
        if 'PROJECT_SOURCE_DIR' in call or '../' in call or '/src' in call:
            errors.append('%s: adds another folder to the include path of %s' % (rel, name))


def check_links_everywhere(src, errors):
    """target_link_libraries(ompl_kef_LIB ...) written in any CMake file links only what LIB may use."""
    for root, dirs, names in os.walk(src):
        dirs[:] = [d for d in dirs if not d.startswith(('build', '.'))]
        for n in names:
            if n != 'CMakeLists.txt' and not n.endswith('.cmake'):
                continue
            path = os.path.join(root, n)
            text = re.sub(r'#[^\n]*', '', open(path, encoding='utf-8').read())
            for lib, args in re.findall(r'target_link_libraries\(\s*ompl_kef_(\w+)\b([^)]*)\)', text):
                if lib not in LIBRARIES:
                    continue
                for used in sorted(set(re.findall(r'ompl_kef(?:::|_)(\w+)', args)) - NOT_LIBRARIES - {lib}):
                    if (used in LIBRARIES and used not in LIBRARIES[lib][1]) or used in UMBRELLAS:
                        errors.append('%s: links ompl_kef_%s to ompl_kef::%s, which %s may not use'
                                      % (os.path.relpath(path, src), lib, used, lib))


def check_users(src, errors):
    """Applications, tests, benchmarks and tools: public headers only, never compat's forwarding headers."""
    private_dirs = {os.path.join(LIBRARIES[n][0], 'src') for n in LIBRARIES}
    for top in ('apps', 'tests', 'benchmarks', 'tools', 'catalogue', 'planners', 'collision', 'robots', 'util',
                'ompl_kef'):
        for path in sources(os.path.join(src, top)):
            rel = os.path.relpath(path, src)
            if rel.startswith('tests/consumer/'):
                continue  # the consumer test builds against the forwarding headers on purpose
            text = strip_comments(open(path, encoding='utf-8').read())
            for kind, inc in INCLUDE.findall(text):
                if kind == '<' and inc.startswith('ompl_kef/') and os.path.exists(
                        os.path.join(src, 'compat', 'include', inc)):
                    errors.append('%s: #include <%s> is a forwarding header; include the new path' % (rel, inc))
                if kind == '"' and rel not in PRIVATE_INCLUDE_EXCEPTIONS and not any(
                        rel.startswith(d) for d in private_dirs) and not rel.startswith(('apps/', 'tests/', 'tools/',
                                                                                         'benchmarks/')):
                    continue
                if kind == '"' and any(os.path.exists(os.path.join(src, d, inc)) for d in private_dirs) and \
                        not any(rel.startswith(d) for d in private_dirs) and rel not in PRIVATE_INCLUDE_EXCEPTIONS:
                    errors.append('%s: #include "%s" is a private header of a library' % (rel, inc))


def check_tree(src):
    errors = []
    for name, (folder, allowed) in LIBRARIES.items():
        check_library(src, name, folder, allowed, errors)
    check_users(src, errors)
    check_links_everywhere(src, errors)
    return errors


def self_test():
    """A tiny tree that follows the rules but for four planted violations, each of which must be reported."""
    import tempfile
    with tempfile.TemporaryDirectory() as src:
        def write(rel, text):
            os.makedirs(os.path.dirname(os.path.join(src, rel)), exist_ok=True)
            with open(os.path.join(src, rel), 'w') as fh:
                fh.write(text)
        for name, (folder, _) in LIBRARIES.items():
            write(folder + '/CMakeLists.txt', 'ompl_kef_add_library(%s)\n' % name)
            write('%s/include/ompl_kef/%s/A.h' % (folder, name),
                  'namespace ompl_kef\n{\n    namespace %s\n    {\n    }\n}\n' % name)
        write('robots/src/B.cpp', '#include <ompl_kef/planners/A.h>\nnamespace ompl_kef { namespace robots {\n'
              'const char *n = "franka"; } }\n')
        write('util/src/C.cpp', 'namespace ompl_kef { namespace robot { } }\n')
        write('collision/CMakeLists.txt', 'ompl_kef_add_library(collision)\n'
              'target_include_directories(ompl_kef_collision PRIVATE ${PROJECT_SOURCE_DIR}/robots/src)\n')
        write('field/../ompl_kef/field/src/D.cpp', 'namespace ompl_kef::field { }\nnamespace ompl_kef::planners { }\n')
        write('robots/CMakeLists.txt', 'ompl_kef_add_library(robots PUBLIC ompl_kef::ompl_kef)\n')
        write('catalogue/CMakeLists.txt', 'ompl_kef_add_library(catalogue)\n'
              'target_link_libraries(ompl_kef_util PUBLIC ompl_kef_catalogue)\n')
        write('util/include/ompl_kef/util/E.h', '#include <ompl_kef/util/Missing.h>\n'
              'namespace ompl_kef::util { }\n')
        errors = check_tree(src)
        expected = ['robots/src/B.cpp: #include <ompl_kef/planners/A.h>', 'robots/src/B.cpp: string "franka"',
                    'util/src/C.cpp: does not declare namespace ompl_kef::util',
                    'collision/CMakeLists.txt: adds another folder',
                    'ompl_kef/field/src/D.cpp: declares namespace ompl_kef::planners',
                    'robots/CMakeLists.txt: links ompl_kef::ompl_kef',
                    'catalogue/CMakeLists.txt: links ompl_kef_util to ompl_kef::catalogue',
                    'util/include/ompl_kef/util/E.h: #include <ompl_kef/util/Missing.h>: no such public header']
        missing = [e for e in expected if not any(x.startswith(e) for x in errors)]
        for e in missing:
            print('self-test: not reported:', e)
        if len(errors) != len(expected):
            print('self-test: expected %d violations, got %d:' % (len(expected), len(errors)), *errors, sep='\n  ')
        return 1 if missing or len(errors) != len(expected) else 0


def main():
    if sys.argv[1:] == ['--self-test']:
        return self_test()
    src = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else '.')
    errors = check_tree(src)
    for e in errors:
        print(e)
    print('%d layout violation(s) in %d libraries' % (len(errors), len(LIBRARIES)))
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
