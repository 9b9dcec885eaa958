"""Which figures each kind of run gets (run_kinds.py tells the kind).  Each
entry takes the folders of that kind and returns their figures (figure_spec),
several folders overlaid where they share axes."""

import figures_convergence
import figures_method_lab
import figures_regions
import figures_scenes
import figures_solve
import figures_stability
import figures_step_limit
import figures_stiffness_sweep
import figures_work_precision

# In the order of the report's page
FIGURES = {
    "convergence": figures_convergence.figures,
    "stability": figures_stability.figures,
    "region": figures_regions.figures,
    "work-precision": figures_work_precision.figures,
    "step-limit": figures_step_limit.figures,
    "scene-runs": figures_scenes.figures,
    "simulate": figures_scenes.figures,
    "solve": figures_solve.figures,
    "method-lab": figures_method_lab.figures,
    "stiffness-sweep": figures_stiffness_sweep.figures,
}


def grouped(folder_kinds):
    """[(figures function, folders)] for (folder, kinds) pairs: folders whose kinds
    share a figures function (simulate runs and folders of them) go together."""
    groups = {}
    for folder, kinds in folder_kinds:
        for kind in kinds:
            folders = groups.setdefault(FIGURES[kind], [])
            if folder not in folders:
                folders.append(folder)
    return list(groups.items())
