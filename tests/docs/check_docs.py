#!/usr/bin/env python3
"""Checks every code block of README.md and docs/**/*.md, and what a reader sees around them.

    check_docs.py SOURCE_DIR BINARY_DIR [--keep]

A fenced block is checked according to its language and to a marker, an HTML comment on the
line just before the fence:

  <!-- file: PATH -->         the block is the whole file PATH (relative to the source tree's
                              root): it is written into a scratch tree of its own, where C++ and
                              CMake files under user/controllers/NAME/ are built together as one
                              CMake project against this build, and experiments are run
  <!-- fragment of PATH -->   the block is a part of the file PATH of the source tree: its lines
                              (spaces at both ends and empty lines left out) appear there in a row
  <!-- not checked: WHY -->   left alone, for the reason given

Without a marker:
  xml    a whole experiment (<swarmanoid-configuration> or <argos-configuration>) is run for one
         tick; anything else must say where it comes from (fragment of)
  sh     checked with `bash -n`; `swarmanoid new controller NAME` is run, and what it writes
         built with the other controllers and run for 100 ticks, in which every robot must move;
         every `swarmanoid COMMAND` line's options must be in
         `swarmanoid COMMAND --help`, every path into the tree (experiments/, scripts/, user/,
         docs/, tests/, real_robot/) must exist (or be written by a file block of the same page,
         or by `swarmanoid new controller NAME`); README's `scripts/test` line must be the
         command that .ci/run runs
  cpp, cmake, lua   need a marker
  text, or no language   a sample of output: not checked

Everywhere in the pages: no machine paths (/work/..., /tmp/NAME), no issue numbers; every
relative link, and every `path` into the tree that the prose names, is a file of the tree (or one
a block writes). Every failure names the page, the block's line and why.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

MARKER = re.compile(r"^\s*<!--\s*(file:|fragment of|not checked:)\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^(\s*)```\s*([A-Za-z0-9_+-]*)\s*$")
MACHINE_PATH = re.compile(r"(/work/|/tmp/[A-Za-z0-9_])")
ISSUE_NUMBER = re.compile(r"\b[Ii]ssues? \d+|\(#\d+\)|\bPR \d+")
PROSE_PATH = re.compile(r"`((?:common|simulator|plugins|user|experiments|scripts|tests|real_robot|docs|cmake)/"
                        r"[A-Za-z0-9_./-]*)`")
TREE_PATH = re.compile(r"^(experiments|scripts|user|docs|tests|real_robot)/[A-Za-z0-9_./-]+$")


class Block:
    def __init__(self, page, line, lang, text, marker, arg):
        self.page, self.line, self.lang, self.text, self.marker, self.arg = page, line, lang, text, marker, arg

    def where(self):
        label = f"```{self.lang}" if self.lang else "```"
        return f"{self.page}:{self.line}: the {label} block"


def pages(src):
    out = [os.path.join(src, "README.md")]
    for root, _, files in os.walk(os.path.join(src, "docs")):
        out += [os.path.join(root, f) for f in files if f.endswith(".md")]
    return sorted(out)


def parse(src, path, errors):
    rel = os.path.relpath(path, src)
    lines = open(path, encoding="utf-8").read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, lang = i, m.group(2)
        j = i + 1
        while j < len(lines) and not re.match(r"^\s*```\s*$", lines[j]):
            j += 1
        if j == len(lines):
            errors.append(f"{rel}:{start + 1}: a ``` block is never closed")
            break
        marker = arg = None
        if start > 0:
            mm = MARKER.match(lines[start - 1])
            if mm:
                marker, arg = mm.group(1).rstrip(":").replace("fragment of", "fragment"), mm.group(2)
        indent = len(m.group(1))
        body = "\n".join(l[indent:] if l[:indent].strip() == "" else l for l in lines[start + 1:j]) + "\n"
        blocks.append(Block(rel, start + 1, lang, body, marker, arg))
        i = j + 1
    return blocks, lines


def normalized(text):
    return [l.strip() for l in text.split("\n") if l.strip()]


def check_fragment(src, b, errors):
    target = os.path.join(src, b.arg)
    if not os.path.isfile(target):
        errors.append(f"{b.where()} is marked as a fragment of {b.arg}, which does not exist")
        return
    want, have = normalized(b.text), normalized(open(target, encoding="utf-8", errors="replace").read())
    if not want:
        errors.append(f"{b.where()} is empty")
        return
    best, best_at = 0, None
    for k in range(len(have)):
        n = 0
        while n < len(want) and k + n < len(have) and have[k + n] == want[n]:
            n += 1
        if n == len(want):
            return
        if n > best:
            best, best_at = n, k
    if best == 0:
        errors.append(f"{b.where()} is marked as a fragment of {b.arg}, but its first line "
                      f"'{want[0]}' is not in that file")
    else:
        errors.append(f"{b.where()} is marked as a fragment of {b.arg}: its first {best} lines match "
                      f"that file's, then the block has '{want[best]}' where the file has "
                      f"'{have[best_at + best] if best_at + best < len(have) else '(the end of the file)'}'")


def help_options(cli, command, cache):
    if command not in cache:
        r = subprocess.run([cli, command, "--help"], capture_output=True, text=True)
        cache[command] = (r.returncode, set(re.findall(r"--[a-z][a-z-]*", r.stdout)))
    return cache[command]


def logical_lines(text):
    out, current = [], ""
    for line in text.split("\n"):
        if line.rstrip().endswith("\\"):
            current += line.rstrip()[:-1] + " "
            continue
        out.append(current + line)
        current = ""
    return out


def check_sh(src, cli, b, written, help_cache, generated, errors):
    r = subprocess.run(["bash", "-n"], input=b.text, capture_output=True, text=True)
    if r.returncode != 0:
        errors.append(f"{b.where()} is not valid shell: {r.stderr.strip()}")
        return
    for line in logical_lines(b.text):
        try:
            tokens = shlex.split(line, comments=True)
        except ValueError as e:
            errors.append(f"{b.where()}: cannot split '{line.strip()}': {e}")
            continue
        if not tokens:
            continue
        if os.path.basename(tokens[0]) == "swarmanoid" and len(tokens) > 1 and not tokens[1].startswith("-"):
            status, options = help_options(cli, tokens[1], help_cache)
            if status != 0:
                errors.append(f"{b.where()}: '{line.strip()}': swarmanoid has no command '{tokens[1]}'")
                continue
            for t in tokens[2:]:
                opt = t.split("=")[0]
                if opt.startswith("--") and opt not in options:
                    errors.append(f"{b.where()}: '{line.strip()}': {opt} is not an option of "
                                  f"`swarmanoid {tokens[1]}` (see swarmanoid {tokens[1]} --help)")
            if tokens[1:3] == ["new", "controller"] and len(tokens) > 3:
                name = tokens[3]
                generated.append((b, name))
                written.update({f"experiments/{name}.xml", f"user/controllers/{name}",
                                f"user/controllers/{name}/{name}.cpp", f"user/controllers/{name}/CMakeLists.txt"})
        for t in tokens:
            t = t.split("=", 1)[-1] if t.startswith("--") else t
            if TREE_PATH.match(t) and not os.path.exists(os.path.join(src, t)) and t not in written:
                errors.append(f"{b.where()}: '{line.strip()}' names {t}, which is not in the source tree")


def check_ci_command(src, blocks, errors):
    ci = [l.strip() for l in open(os.path.join(src, ".ci/run")).read().split("\n")
          if l.strip() and not l.startswith("#") and not l.startswith(("set ", "cd "))]
    readme = [b for b in blocks if b.page == "README.md" and b.lang == "sh"]
    commands = []
    for b in readme:
        for line in logical_lines(b.text):
            tokens = shlex.split(line, comments=True)
            if tokens and tokens[0] == "scripts/test":
                commands.append(" ".join(tokens))
    if not commands:
        errors.append("README.md: no ```sh block runs scripts/test, the command .ci/run runs")
    elif ci != [commands[0]]:
        errors.append(f"README.md: its test command is '{commands[0]}' but .ci/run runs {ci}: they must be the same")


def moved_robots(poses):
    """The robots of a text output whose position at the last tick differs from tick 0's."""
    first, last, last_tick = {}, {}, None
    for line in open(poses).read().split("\n")[1:]:
        f = line.split(",")
        if len(f) < 6 or f[2] not in ("foot-bot", "hand-bot", "eye-bot"):
            continue
        tick, where = int(f[0]), (f[3], f[4], f[5])
        first.setdefault(f[1], where)
        if last_tick is None or tick >= last_tick:
            last_tick = tick
            last[f[1]] = where
    return sorted(r for r in first if last.get(r) != first[r]), sorted(first)


def build_and_run(src, bin_dir, cli, file_blocks, experiments, generated, scratch, errors):
    # The scratch tree: the file blocks, and what experiments refer to by relative path (the
    # Lua scripts of user/controllers/, the images of experiments/).
    root = os.path.join(scratch, "root")
    for d in ("user/controllers", "experiments"):
        os.makedirs(os.path.join(root, d), exist_ok=True)
        for f in os.listdir(os.path.join(src, d)):
            p = os.path.join(src, d, f)
            if os.path.isfile(p) and not f.endswith(".xml"):
                shutil.copy(p, os.path.join(root, d, f))
    origin = {}
    for b in file_blocks:
        path = os.path.join(root, b.arg)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w").write(b.text)
        origin[os.path.normpath(path)] = b
    controllers = sorted({b.arg.split("/")[2] for b in file_blocks
                          if b.arg.startswith("user/controllers/") and b.arg.count("/") >= 3})
    # `swarmanoid new controller NAME` of a page: generated, built with the rest, and its
    # experiment run (below) for 100 ticks, in which its robots must move.
    for b, name in generated:
        r = subprocess.run([cli, "new", "controller", name, "--root", root, "--force"], capture_output=True, text=True)
        if r.returncode != 0:
            errors.append(f"{b.where()}: `swarmanoid new controller {name}` fails: {r.stderr.strip()}")
            return
        controllers = sorted(set(controllers) | {name})
        origin[os.path.normpath(os.path.join(root, "user/controllers", name, name + ".cpp"))] = b
    plugin_path = [os.path.join(bin_dir, "lib", "swarmanoid")]
    for c in controllers:
        if not os.path.isfile(os.path.join(root, "user/controllers", c, "CMakeLists.txt")):
            who = next(b for b in file_blocks if b.arg.startswith(f"user/controllers/{c}/"))
            errors.append(f"{who.where()} is a file of user/controllers/{c}/, but no block of the docs is "
                          f"its user/controllers/{c}/CMakeLists.txt")
            return
    if controllers:
        build = os.path.join(scratch, "build")
        r = subprocess.run(["cmake", "-S", os.path.join(src, "tests/tools/user_project"), "-B", build,
                            f"-DSWARMANOID_SOURCE_DIR={src}", f"-DSWARMANOID_BINARY_DIR={bin_dir}",
                            f"-DGENERATED_ROOT={root}", "-DCONTROLLERS=" + ";".join(controllers),
                            "-DCMAKE_BUILD_TYPE=None"],  # no optimisation: these are built to be checked
                           capture_output=True, text=True)
        if r.returncode == 0:
            r = subprocess.run(["cmake", "--build", build, "-j2"], capture_output=True, text=True)
        if r.returncode != 0:
            out = r.stdout + r.stderr
            # Name the block of each file the compiler complains about, at its line in the page.
            def to_page(m):
                b = origin.get(os.path.normpath(m.group(1)))
                return f"{b.page}:{b.line + int(m.group(2))}" if b else m.group(0)
            out = re.sub(r"(/[^\s:]+):(\d+)", to_page, out)
            lines = [l for l in out.split("\n") if "error" in l or "undefined" in l][:15]
            errors.append("the docs' C++ blocks (" + ", ".join(controllers) + ") do not build:\n    " +
                          "\n    ".join(lines or out.split("\n")[-20:]))
            return
        plugin_path.insert(0, os.path.join(build, "plugins"))
    env = dict(os.environ, SWARMANOID_PLUGIN_PATH=":".join(plugin_path))
    for b, name in generated:
        out = os.path.join(scratch, "out", "new_" + name)
        r = subprocess.run([cli, "run", os.path.join(root, "experiments", name + ".xml"), "--ticks", "100", "--quiet",
                            "--out", out], capture_output=True, text=True, env=env, cwd=root)
        if r.returncode != 0:
            errors.append(f"{b.where()}: the experiment `swarmanoid new controller {name}` writes does not run: "
                          f"{r.stderr.strip()}")
            continue
        moved, robots = moved_robots(os.path.join(out, "poses.csv"))
        if not robots or moved != robots:
            errors.append(f"{b.where()}: in the experiment `swarmanoid new controller {name}` writes, only "
                          f"{len(moved)} of {len(robots)} robots moved in 100 ticks")
    for k, (b, rel) in enumerate(experiments):
        path = os.path.join(root, rel)
        if b.marker != "file":
            open(path, "w").write(b.text)
        out = os.path.join(scratch, "out", str(k))
        r = subprocess.run([cli, "run", path, "--ticks", "1", "--quiet", "--out", out], capture_output=True,
                           text=True, env=env, cwd=root)
        if r.returncode != 0:
            # "FILE:N:" in the message: line N of the block, named by its line in the page.
            message = re.sub(re.escape(path) + r":(\d+)", lambda m: f"{b.page}:{b.line + int(m.group(1))}",
                             r.stderr.strip()).replace(path, b.page)
            errors.append(f"{b.where()}: the experiment does not run (swarmanoid run --ticks 1): {message}")


def main():
    src, bin_dir = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    keep = "--keep" in sys.argv
    cli = os.path.join(bin_dir, "bin", "swarmanoid")
    errors, blocks, prose_paths = [], [], []
    for path in pages(src):
        page_blocks, lines = parse(src, path, errors)
        rel = os.path.relpath(path, src)
        for n, line in enumerate(lines, 1):
            if MACHINE_PATH.search(line):
                errors.append(f"{rel}:{n}: a machine path ({MACHINE_PATH.search(line).group(0)}...): "
                              "a reader's machine has another layout")
            if ISSUE_NUMBER.search(line):
                errors.append(f"{rel}:{n}: an issue number ('{ISSUE_NUMBER.search(line).group(0)}'): say what it is instead")
        # Relative links and images: the file they name is in the tree. Paths in `code` into
        # the tree: checked once every block is read (some are written by blocks).
        in_fence = False
        for n, line in enumerate(lines, 1):
            if FENCE.match(line) or re.match(r"^\s*```\s*$", line):
                in_fence = not in_fence
            if in_fence:
                continue
            for path_text in PROSE_PATH.findall(line):
                prose_paths.append((rel, n, path_text))
            for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", line):
                if re.match(r"^[a-z]+:", target):
                    continue
                if not os.path.exists(os.path.normpath(os.path.join(os.path.dirname(path), target))):
                    errors.append(f"{rel}:{n}: the link to {target} names no file of the tree")
        blocks += page_blocks
    check_ci_command(src, blocks, errors)
    file_blocks = [b for b in blocks if b.marker == "file"]
    experiments, help_cache, counts, generated = [], {}, {}, []
    written = {}  # per page: the paths its file blocks and `swarmanoid new` lines write
    for b in blocks:
        counts[b.marker or b.lang or "output"] = counts.get(b.marker or b.lang or "output", 0) + 1
        if b.marker == "not checked":
            if not b.arg:
                errors.append(f"{b.where()}: <!-- not checked: --> needs a reason")
            continue
        if b.marker == "fragment":
            check_fragment(src, b, errors)
            continue
        whole_experiment = b.lang == "xml" and re.match(r"\s*(<\?xml[^>]*>\s*)?(<!--.*?-->\s*)*<(swarmanoid|argos)-configuration",
                                                        b.text, re.S)
        if b.marker == "file":
            if whole_experiment:
                experiments.append((b, b.arg))
            continue
        if b.lang in ("", "text", "console"):
            continue
        if b.lang == "xml":
            if whole_experiment:
                name = re.sub(r"[^A-Za-z0-9]+", "_", b.page) + f"_{b.line}.xml"
                experiments.append((b, os.path.join("experiments", name)))
            else:
                errors.append(f"{b.where()} is a part of an experiment: say which file it comes from with "
                              "<!-- fragment of PATH --> on the line before it (or <!-- file: PATH --> "
                              "for a whole file)")
            continue
        if b.lang == "sh":
            page_written = written.setdefault(b.page, {f.arg for f in file_blocks if f.page == b.page})
            check_sh(src, cli, b, page_written, help_cache, generated, errors)
            continue
        errors.append(f"{b.where()} has no marker: a {b.lang} block needs <!-- file: PATH --> (a whole file, "
                      "built and run) or <!-- fragment of PATH --> (a part of a file of the tree) on the line "
                      "before it")
    # A path the prose names is in the tree, or written by a block or by `swarmanoid new`; a
    # segment in capitals (NAME, TARGET) is a placeholder.
    made = {b.arg for b in file_blocks} | {p for page in written.values() for p in page}
    made |= {os.path.dirname(p) + "/" for p in made}
    for rel, n, path_text in prose_paths:
        if any(seg.isupper() for seg in re.split(r"[/.]", path_text) if seg):
            continue
        if not os.path.exists(os.path.join(src, path_text)) and path_text not in made and path_text.rstrip("/") not in made:
            errors.append(f"{rel}:{n}: `{path_text}` is not in the source tree")
    scratch = tempfile.mkdtemp(prefix="swarmanoid_docs_")
    try:
        build_and_run(src, bin_dir, cli, file_blocks, experiments, generated, scratch, errors)
    finally:
        if keep:
            print(f"scratch tree kept in {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    if errors:
        print(f"{len(errors)} problems in the documentation:")
        for e in errors:
            print("  " + e)
        sys.exit(1)
    print(f"docs: {len(blocks)} blocks checked ({', '.join(f'{v} {k}' for k, v in sorted(counts.items()))}), "
          f"{len(experiments) + len(generated)} experiments run, {len(generated)} generated controllers built")


if __name__ == "__main__":
    main()
