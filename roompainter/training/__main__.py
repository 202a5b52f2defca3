import sys

# `python -m roompainter.training pbr ...` trains the demo PBR estimator, `... words ...` teaches the demo model
# new words, `... fast ...` distils the few-step demo student,
# `... adapter ...` trains the demo image adapter; anything else trains the demo model.
if sys.argv[1:2] == ["pbr"]:
    from .pbr import main
    sys.exit(main(sys.argv[2:]))
if sys.argv[1:2] == ["fast"]:
    from .fast import main
    sys.exit(main(sys.argv[2:]))
if sys.argv[1:2] == ["adapter"]:
    from .adapter import main
    sys.exit(main(sys.argv[2:]))
if sys.argv[1:2] == ["words"]:
    from .words import main
    sys.exit(main(sys.argv[2:]))

from .train import main  # noqa: E402 - chosen by the first argument

sys.exit(main())
