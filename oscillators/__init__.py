"""oscillators: the tested package behind the executable companion to the textbook chapter
"Autonomous Single Oscillator" (conservative, dissipative and self-excited oscillators with one
degree of freedom).

The system objects live in :mod:`oscillators.models` (and :mod:`oscillators.nonsmooth` for
friction); analyses are functions applied to them: :func:`simulate`, :func:`period`,
:func:`limit_cycle`, :func:`lindstedt`, :func:`averaging`, ...

Examples
--------
>>> import oscillators as osc
>>> round(osc.period(osc.duffing(0.0), amplitude=1.0), 12) == round(2 * 3.141592653589793, 12)
True
"""

from . import check as check  # answer checkers: osc.check.exercise_5_3_period(...)
from .accuracy import *  # noqa: F403
from .asymptotics import *  # noqa: F403
from .averaging import *  # noqa: F403
from .bifurcation import *  # noqa: F403
from .book import *  # noqa: F403
from .conservative import *  # noqa: F403
from .cycles import *  # noqa: F403
from .dissipative_plots import *  # noqa: F403
from .exact import *  # noqa: F403
from .lienard import *  # noqa: F403
from .lindstedt import *  # noqa: F403
from .manifolds import *  # noqa: F403
from .models import *  # noqa: F403
from .nonsmooth import *  # noqa: F403
from .plot import *  # noqa: F403
from .relaxation import *  # noqa: F403
from .self_excited import *  # noqa: F403
from .simulate import *  # noqa: F403
from .sketches import *  # noqa: F403
from .stability import *  # noqa: F403
from .symbolic import *  # noqa: F403
from .systems import *  # noqa: F403
from .variational import *  # noqa: F403
from .widgets import *  # noqa: F403
from .widgets_asymptotic import *  # noqa: F403
from .widgets_dissipative import *  # noqa: F403
from .widgets_self_excited import *  # noqa: F403

__version__ = "0.1.0"
