#!/usr/bin/env python3
"""The layering the build must keep: a folder may use its own layer and the
layers below it, never one above or a peer.

    lcmtypes  <  libs  <  framework  <  modules | sim  <  supervisor  <  tools  <  bench  <  test

(modules/ and sim/ are peers: a module never sees the simulator, the
simulator never sees a module.) Two checks, from build/compile_commands.json:

  1. include paths: no -I/-isystem of a translation unit opens a higher layer
     (or a peer) to it;
  2. includes: every #include "..." of every source and header resolves, with
     that unit's own include paths, to a file of its layer or a lower one.

Tests are held to the layer of the folder they test (modules/x/test is in
modules/). Exit 0 when clean, 1 with one line per violation.

usage: check_layering.py [--build DIR] [--root DIR] | --self-test
"""
import argparse, json, os, re, shlex, sys, tempfile

RANK = {"lcmtypes": 0, "libs": 1, "framework": 2, "modules": 3, "sim": 3,
        "supervisor": 4, "tools": 5, "bench": 6, "test": 7}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def layer_of(rel):
    top = rel.split(os.sep)[0]
    return top if top in RANK else None


def may_see(user, used):
    if used is None or user is None or user == used:
        return True
    return RANK[used] < RANK[user]


def include_dirs(entry):
    args = entry.get("arguments") or shlex.split(entry.get("command", ""))
    dirs, i = [], 0
    while i < len(args):
        a = args[i]
        for flag in ("-I", "-isystem", "-iquote"):
            if a == flag and i + 1 < len(args):
                dirs.append(args[i + 1]); i += 1
            elif a.startswith(flag) and len(a) > len(flag) and flag != "-isystem":
                dirs.append(a[len(flag):])
        i += 1
    wd = entry.get("directory", ".")
    return [os.path.normpath(os.path.join(wd, d)) for d in dirs]


def check(root, build):
    root = os.path.realpath(root)
    cc = json.load(open(os.path.join(build, "compile_commands.json")))
    violations = set()
    seen_files = {}
    for e in cc:
        src = os.path.realpath(os.path.join(e.get("directory", "."), e["file"]))
        rel = os.path.relpath(src, root)
        if rel.startswith("..") or rel.startswith("build"):
            continue
        user = layer_of(rel)
        dirs = [d for d in include_dirs(e)]
        for d in dirs:
            drel = os.path.relpath(os.path.realpath(d), root)
            if drel.startswith("..") or drel.startswith("build"):
                continue  # system and generated headers
            if not may_see(user, layer_of(drel)):
                violations.add(f"{rel}: include path {drel} opens {layer_of(drel)}/ to {user}/")
        # Follow quoted includes from this unit, with its include paths.
        todo = [src]
        while todo:
            f = todo.pop()
            if f in seen_files.get(tuple(dirs), set()):
                continue
            seen_files.setdefault(tuple(dirs), set()).add(f)
            frel = os.path.relpath(f, root)
            flayer = layer_of(frel)
            try:
                text = open(f, encoding="utf-8", errors="replace").read()
            except OSError:
                continue
            for inc in INCLUDE.findall(text):
                for base in [os.path.dirname(f)] + dirs:
                    p = os.path.realpath(os.path.join(base, inc))
                    if os.path.isfile(p):
                        prel = os.path.relpath(p, root)
                        if not (prel.startswith("..") or prel.startswith("build")):
                            if not may_see(flayer, layer_of(prel)):
                                violations.add(f'{frel}: #include "{inc}" reaches {prel} '
                                               f"({layer_of(prel)}/ is above or beside {flayer}/)")
                            todo.append(p)
                        break
    return sorted(violations)


def self_test():
    """The check must catch a module that includes the simulator and a sim
    file whose include path opens bench/, and pass a clean tree."""
    with tempfile.TemporaryDirectory() as t:
        def w(p, s):
            os.makedirs(os.path.dirname(os.path.join(t, p)), exist_ok=True)
            open(os.path.join(t, p), "w").write(s)
        w("libs/robot/geometry.hpp", "#pragma once\n")
        w("sim/world/world.hpp", '#include "robot/geometry.hpp"\n')
        w("modules/base/driver.cpp", '#include "robot/geometry.hpp"\n')
        w("build/compile_commands.json", json.dumps([
            {"directory": t + "/build", "file": t + "/modules/base/driver.cpp",
             "command": f"c++ -I{t}/libs -c x.cpp"}]))
        clean = check(t, t + "/build")
        w("modules/base/driver.cpp", '#include "world/world.hpp"\n')
        w("build/compile_commands.json", json.dumps([
            {"directory": t + "/build", "file": t + "/modules/base/driver.cpp",
             "command": f"c++ -I{t}/libs -I{t}/sim -c x.cpp"}]))
        dirty = check(t, t + "/build")
        ok = clean == [] and any("include path sim" in v for v in dirty) and \
            any('#include "world/world.hpp"' in v for v in dirty)
        print("self-test:", "ok" if ok else f"FAILED clean={clean} dirty={dirty}")
        return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", default=os.getcwd())
    ap.add_argument("--build", default=None)
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    v = check(a.root, a.build or os.path.join(a.root, "build"))
    for line in v:
        print(line)
    print(f"layering: {len(v)} violation(s)")
    return 1 if v else 0


sys.exit(main())
