"""Response bodies of /api/controllers: the controller registry as the dashboard reads it."""

from __future__ import annotations

from pydantic import BaseModel, Field

from wmrlab.core.controllers import Controller


class GainPublic(BaseModel):
    name: str
    symbol: str = Field(description="LaTeX, e.g. K_{p1}")
    unit: str
    description: str
    default: float = Field(description="The controller's default value: the thesis's GA result (Tables 5.1, 5.2, "
                                       "5.9) for BSC, BSC+PID and BSC+NPID, the controller's own otherwise")
    thesis: float = Field(description="Same as default (kept for earlier clients)")
    bounds: tuple[float, float] = Field(description="Default GA search interval [lo, hi] (Table 4.1)")


class ControllerPublic(BaseModel):
    name: str
    label: str
    colour: str = Field(description="CSS colour of the controller in every table and figure")
    description: str
    gains: list[GainPublic]
    options: list[str] = Field(description="Scenario options the controller reads (e.g. npid_delta)")
    equations: list[str] = Field(description="The equations (of the thesis or another source) the law implements")
    source: str = Field(description='"wmrlab" for the built-in controllers, else the providing package')
    compiled: bool = Field(True, description="False for a law that runs in Python outside the compiled loop: "
                                             "its runs are slower")

    @classmethod
    def of(cls, controller: Controller) -> ControllerPublic:
        return cls(
            name=controller.name, label=controller.label, colour=controller.colour,
            description=controller.description, options=list(controller.options),
            equations=list(controller.equations), source=controller.source, compiled=controller.compiled,
            gains=[GainPublic(name=g.name, symbol=g.symbol, unit=g.unit, description=g.description,
                              default=g.default, thesis=g.default, bounds=g.bounds) for g in controller.gains],
        )
