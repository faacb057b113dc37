"""``.. cli-reference:: MODULE``: the command-line reference, generated from the parser.

The parser is not named here: the directive looks in ``MODULE`` for the one public function
annotated to return an :class:`argparse.ArgumentParser` and taking no required argument
(today ``experiments.cli.build_parser``), builds the parser and writes one section per
subcommand: its description, its usage line and every option with its help, choices and
default. The CLI is being reorganised, so the function is found at build time; no such
function, or more than one, is a build error, never an empty page.

argparse has no public way to list a parser's actions, groups or subcommands; like every
argparse documentation tool, this reads ``parser._actions``, ``parser._action_groups`` (and
each group's ``_group_actions``) and the subparsers action's ``_choices_actions`` (the
per-subcommand help).
"""

from __future__ import annotations

import argparse
import importlib
import inspect
import os
import typing
from contextlib import contextmanager

from docutils import nodes
from sphinx.errors import ExtensionError
from sphinx.util.docutils import SphinxDirective

__all__ = ["CliReference", "find_parser_builder", "setup"]

USAGE_WIDTH = "88"  # columns argparse wraps usage lines at (it reads $COLUMNS)


def _returns_parser(fn) -> bool:
    try:
        ret = typing.get_type_hints(fn).get("return")
    except Exception:  # an unresolvable annotation: fall back to its text
        ret = fn.__annotations__.get("return")
        return isinstance(ret, str) and ret.rsplit(".", 1)[-1] == "ArgumentParser"
    return inspect.isclass(ret) and issubclass(ret, argparse.ArgumentParser)


def find_parser_builder(module_name: str):
    """The one public function of ``module_name`` that returns an ``ArgumentParser`` and has
    no required parameter; ``ExtensionError`` if there is none or more than one."""
    try:
        mod = importlib.import_module(module_name)
    except ImportError as exc:
        raise ExtensionError(f"cli-reference: cannot import {module_name}: {exc}") from exc
    found = []
    for name, fn in inspect.getmembers(mod, inspect.isfunction):
        if name.startswith("_") or fn.__module__ != mod.__name__ or not _returns_parser(fn):
            continue
        params = inspect.signature(fn).parameters.values()
        if all(p.default is not p.empty or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
               for p in params):
            found.append(fn)
    if len(found) != 1:
        names = ", ".join(f.__name__ for f in found) or "none"
        raise ExtensionError(
            f"cli-reference: expected one public function of {module_name} returning an "
            f"argparse.ArgumentParser with no required argument, found {names}"
        )
    return found[0]


@contextmanager
def _columns(width: str):
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = width
    try:
        yield
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old


def _expand_help(action: argparse.Action, prog: str) -> str:
    """The help text with argparse's ``%(default)s``-style fields filled in."""
    if not action.help or action.help == argparse.SUPPRESS:
        return ""
    fields = {k: v for k, v in vars(action).items() if v is not argparse.SUPPRESS}
    fields["prog"] = prog
    if action.choices is not None:
        fields["choices"] = ", ".join(str(c) for c in action.choices)
    return action.help % fields


def _option_term(action: argparse.Action) -> str:
    names = ", ".join(action.option_strings) or (action.metavar or action.dest)
    if action.option_strings and action.nargs != 0:
        meta = action.metavar or action.dest.upper()
        if isinstance(meta, tuple):
            meta = " ".join(meta)
        names += f" {meta}" + (" ..." if action.nargs in ("+", "*") else "")
    return names


def _sentence(text: str) -> str:
    """``text`` ending with a full stop (argparse help is often a phrase)."""
    text = text.strip()
    return text if not text or text[-1] in ".!?:" else text + "."


def _option_text(action: argparse.Action, prog: str) -> str:
    parts = [_sentence(_expand_help(action, prog))]
    if action.choices is not None and "choices" not in (action.help or ""):
        parts.append("Choices: " + ", ".join(str(c) for c in action.choices) + ".")
    shown = action.default not in (None, False, argparse.SUPPRESS) and action.nargs != 0
    if shown and "%(default)" not in (action.help or ""):
        parts.append(f"Default: {action.default}.")
    return " ".join(p for p in parts if p)


class CliReference(SphinxDirective):
    """Sections for the parser built by the module's parser function (module docstring)."""

    required_arguments = 1
    has_content = False

    def run(self) -> list[nodes.Node]:
        builder = find_parser_builder(self.arguments[0])
        with _columns(USAGE_WIDTH):
            parser = builder()
            out: list[nodes.Node] = [
                nodes.paragraph(text=f"Generated at build time from "
                                     f"{builder.__module__}.{builder.__name__}()."),
                nodes.paragraph(text=_sentence(parser.description or "")),
                nodes.literal_block(text=parser.format_usage().strip(), language="text"),
            ]
            out += self._option_lists(parser)
            subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
            if not subs:
                raise ExtensionError(f"cli-reference: {builder.__name__}() has no subcommands")
            helps = {a.dest: a.help for a in subs[0]._choices_actions}
            for name, sub in subs[0].choices.items():
                out.append(self._command(name, sub, helps.get(name)))
        return out

    def _section(self, title: str, ident: str) -> nodes.section:
        sec = nodes.section(ids=[nodes.make_id(ident)])
        sec += nodes.title(text=title)
        self.state.document.note_implicit_target(sec, sec)
        return sec

    def _option_lists(self, parser: argparse.ArgumentParser) -> list[nodes.Node]:
        """A rubric (the argument group's title) and a definition list per argument group."""
        out: list[nodes.Node] = []
        for group in parser._action_groups:
            rows = nodes.definition_list()
            for action in group._group_actions:
                if isinstance(action, argparse._SubParsersAction | argparse._HelpAction):
                    continue
                item = nodes.definition_list_item()
                item += nodes.term("", "", nodes.literal(text=_option_term(action)))
                item += nodes.definition(
                    "", nodes.paragraph(text=_option_text(action, parser.prog)))
                rows += item
            if rows.children:
                out += [nodes.rubric(text=group.title or "arguments"), rows]
        return out

    def _command(self, name: str, sub: argparse.ArgumentParser, help_text: str | None):
        sec = self._section(sub.prog, f"cli-{name}")
        for text in (help_text, sub.description):
            if text and text != argparse.SUPPRESS:
                sec += nodes.paragraph(text=_sentence(text))
        sec += nodes.literal_block(text=sub.format_usage().strip(), language="text")
        sec += self._option_lists(sub)
        return sec


def setup(app):
    """Register the directive."""
    app.add_directive("cli-reference", CliReference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
