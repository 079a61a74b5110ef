from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.solve_phase import SolvePhase
from typing import cast






T = TypeVar("T", bound="Progress")



@_attrs_define
class Progress:
    """ The latest stored iteration.

        Attributes:
            iteration (int):
            cost (float | None):
            psi_norm (float | None):
            gamma (float | None):
            phase (None | SolvePhase): That iteration's phase (null for one stored before this field existed).
            mass_kg (float | None): Entry mass of that iterate (kg).
            max_q_pa (float | None): Its maximum dynamic pressure (Pa).
     """

    iteration: int
    cost: float | None
    psi_norm: float | None
    gamma: float | None
    phase: None | SolvePhase
    mass_kg: float | None
    max_q_pa: float | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        iteration = self.iteration

        cost: float | None
        cost = self.cost

        psi_norm: float | None
        psi_norm = self.psi_norm

        gamma: float | None
        gamma = self.gamma

        phase: None | str
        if isinstance(self.phase, SolvePhase):
            phase = self.phase.value
        else:
            phase = self.phase

        mass_kg: float | None
        mass_kg = self.mass_kg

        max_q_pa: float | None
        max_q_pa = self.max_q_pa


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "iteration": iteration,
            "cost": cost,
            "psi_norm": psi_norm,
            "gamma": gamma,
            "phase": phase,
            "mass_kg": mass_kg,
            "max_q_pa": max_q_pa,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        iteration = d.pop("iteration")

        def _parse_cost(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        cost = _parse_cost(d.pop("cost"))


        def _parse_psi_norm(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        psi_norm = _parse_psi_norm(d.pop("psi_norm"))


        def _parse_gamma(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        gamma = _parse_gamma(d.pop("gamma"))


        def _parse_phase(data: object) -> None | SolvePhase:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                phase_type_0 = SolvePhase(data)



                return phase_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SolvePhase, data)

        phase = _parse_phase(d.pop("phase"))


        def _parse_mass_kg(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg"))


        def _parse_max_q_pa(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_q_pa = _parse_max_q_pa(d.pop("max_q_pa"))


        progress = cls(
            iteration=iteration,
            cost=cost,
            psi_norm=psi_norm,
            gamma=gamma,
            phase=phase,
            mass_kg=mass_kg,
            max_q_pa=max_q_pa,
        )


        progress.additional_properties = d
        return progress

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
