"""sailforce.ConfigError: a scenario or sweep error, with where it was found."""

import re

# The host's messages (core/api/src/config.cpp, core/host/src/toml_reader.cpp) read
#   FILE:LINE: PATH: "KEY" = VALUE: RULE      a key's value   (FILE:LINE: only for a file)
#   FILE:LINE: PATH: RULE                     a table
#   FILE:LINE:COL: malformed TOML: ...        the parser
#   FILE: cannot read scenario file
# so the fields are parsed back out of the text: the C++ exception carries only the message.
_POSITION = re.compile(r"^(?P<file>[^\s\"][^\"]*?):(?P<line>\d+)(?::(?P<column>\d+))?: (?P<rest>.*)$", re.S)
_NO_LINE = re.compile(r"^(?P<file>[^\s\"][^\":]*\.toml): (?P<rest>.*)$", re.S)
_KEY = re.compile(r"^(?:(?P<path>[^\"]*?): )?\"(?P<key>[^\"]*)\"", re.S)


class ConfigError(ValueError):
    """A scenario, sweep or model setting that is missing, mistyped or out of range.

    Attributes (None where the message has none): ``file`` (as given to load), ``line``
    (1-based), ``column`` (malformed TOML only), ``path`` (the table, e.g. ``forces[2]
    (prp.gridded)``) and ``key`` (the offending key, e.g. ``resolution_deg``). ``str(err)`` is the
    host's full message, the one ``sailprop`` prints.
    """

    def __init__(self, message, file=None, line=None, column=None, path=None, key=None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.path = path
        self.key = key

    @classmethod
    def from_message(cls, message):
        file = line = column = None
        rest = message
        m = _POSITION.match(message) or _NO_LINE.match(message)
        if m:
            file, rest = m.group("file"), m.group("rest")
            if "line" in m.groupdict() and m.group("line"):
                line = int(m.group("line"))
            if "column" in m.groupdict() and m.group("column"):
                column = int(m.group("column"))
        path = key = None
        if not rest.startswith("malformed TOML"):
            k = _KEY.match(rest)
            if k:
                path, key = k.group("path") or None, k.group("key")
            elif ": " in rest:
                path = rest.split(": ", 1)[0]
        return cls(message, file=file, line=line, column=column, path=path, key=key)

    def __reduce__(self):
        return (type(self), (self.message, self.file, self.line, self.column, self.path, self.key))
