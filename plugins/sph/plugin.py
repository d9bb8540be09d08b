"""The runner-facing SPH plugin: builds an SPHRun for the planned effects and runs it."""

from __future__ import annotations

from tsunamicase.plugin_api import Plugin, PluginError


class SPHPlugin(Plugin):
    name = "sph"

    def run(self, scene, effects, inputs, ctx):
        from .driver import SPHRun

        if scene.tank_lo is None:
            raise PluginError("the SPH plugin needs domain.tank")
        return SPHRun(scene, frozenset(effects), ctx.options, ctx).run()
