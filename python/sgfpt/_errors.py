"""The exceptions sgfpt raises (the C++ core's errors, translated by the extension module)."""


class SgfptError(Exception):
    """Base class of sgfpt's own exceptions."""


class DescriptorError(SgfptError, ValueError):
    """An invalid descriptor (experiment, suite, accuracy study, tune, sigmoid): nothing was run
    or written.

    ``errors`` lists every problem found, in document order, as ``(pointer, message)`` pairs;
    ``pointer`` is the RFC 6901 JSON pointer of the offending value, written ``"/"`` for the
    document itself as the CLI writes it, e.g. ``("/controller/adaptation/A", "expected a
    number, got \\"x\\"")``. The message is one line ``"<pointer>: <message>"`` per problem.
    """

    def __init__(self, message, errors=()):
        super().__init__(message)
        self.errors = [(str(p), str(m)) for p, m in errors]


class OutputRefused(SgfptError, ValueError):
    """The output directory may not be written: it exists (without ``force``), is not a
    directory sgfpt wrote of that kind, or is a protected place. Nothing was written."""


class UsageError(SgfptError, ValueError):
    """A suite directory used the wrong way: it exists without ``resume``/``force``, holds
    another suite, or its inputs changed since the suite began."""


class ReferenceFailed(SgfptError, RuntimeError):
    """The reference run of an accuracy study failed: there is nothing to compare with, and
    nothing was written."""


class TuneAtBound(SgfptError, RuntimeError):
    """``tune(..., require_interior=True)`` found a best parameter within 1 % of its range's
    bound (the optimum may be outside the range). The tune directory is complete; ``result``
    is its TuneResult (``result.at_bound`` names the parameters)."""

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result
