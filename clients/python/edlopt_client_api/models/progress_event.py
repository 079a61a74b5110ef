from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.progress_event_phase import ProgressEventPhase
from ..models.progress_event_stage import ProgressEventStage
from typing import cast

if TYPE_CHECKING:
  from ..models.design import Design





T = TypeVar("T", bound="ProgressEvent")



@_attrs_define
class ProgressEvent:
    """ 
        Attributes:
            iteration (int): The job's row number, monotone over its pre-solve stages and the case's own iterations (a warm-
                started job has no pre-solve rows).
            stage (ProgressEventStage): The solve the iteration belongs to: `presolve` (the case relaxed: no path bounds, a
                tight alpha box widened), `presolve_bounded` (the case under its bounds at a coarser step), `main` (the case
                itself; its iterations are `result_summary.iterations`). Rows stored before stages were recorded read `main`.
                docs/algorithm.md §8.
            stage_iteration (int): The iteration's number within its stage, from 0 (a restarted pre-solve stage counts from
                0 again); for older rows the row number.
            stage_step_s (float | None): The stage's integration step (s); null for rows stored before stages were recorded.
            cost (float | None):
            mass_kg (float | None):
            penalty (float | None):
            psi_norm (float | None): Weighted root-sum-square of psi (each component over its tolerance).
            gamma (float | None):
            step_scale (float | None):
            design (Design):
            max_q_pa (float | None):
            phase (ProgressEventPhase):
     """

    iteration: int
    stage: ProgressEventStage
    stage_iteration: int
    stage_step_s: float | None
    cost: float | None
    mass_kg: float | None
    penalty: float | None
    psi_norm: float | None
    gamma: float | None
    step_scale: float | None
    design: Design
    max_q_pa: float | None
    phase: ProgressEventPhase
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.design import Design # noqa: PLC0415
        iteration = self.iteration

        stage = self.stage.value

        stage_iteration = self.stage_iteration

        stage_step_s: float | None
        stage_step_s = self.stage_step_s

        cost: float | None
        cost = self.cost

        mass_kg: float | None
        mass_kg = self.mass_kg

        penalty: float | None
        penalty = self.penalty

        psi_norm: float | None
        psi_norm = self.psi_norm

        gamma: float | None
        gamma = self.gamma

        step_scale: float | None
        step_scale = self.step_scale

        design = self.design.to_dict()

        max_q_pa: float | None
        max_q_pa = self.max_q_pa

        phase = self.phase.value


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "iteration": iteration,
            "stage": stage,
            "stage_iteration": stage_iteration,
            "stage_step_s": stage_step_s,
            "cost": cost,
            "mass_kg": mass_kg,
            "penalty": penalty,
            "psi_norm": psi_norm,
            "gamma": gamma,
            "step_scale": step_scale,
            "design": design,
            "max_q_pa": max_q_pa,
            "phase": phase,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design import Design # noqa: PLC0415
        d = dict(src_dict)
        iteration = d.pop("iteration")

        stage = ProgressEventStage(d.pop("stage"))




        stage_iteration = d.pop("stage_iteration")

        def _parse_stage_step_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        stage_step_s = _parse_stage_step_s(d.pop("stage_step_s"))


        def _parse_cost(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        cost = _parse_cost(d.pop("cost"))


        def _parse_mass_kg(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg"))


        def _parse_penalty(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        penalty = _parse_penalty(d.pop("penalty"))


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


        def _parse_step_scale(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        step_scale = _parse_step_scale(d.pop("step_scale"))


        design = Design.from_dict(d.pop("design"))




        def _parse_max_q_pa(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_q_pa = _parse_max_q_pa(d.pop("max_q_pa"))


        phase = ProgressEventPhase(d.pop("phase"))




        progress_event = cls(
            iteration=iteration,
            stage=stage,
            stage_iteration=stage_iteration,
            stage_step_s=stage_step_s,
            cost=cost,
            mass_kg=mass_kg,
            penalty=penalty,
            psi_norm=psi_norm,
            gamma=gamma,
            step_scale=step_scale,
            design=design,
            max_q_pa=max_q_pa,
            phase=phase,
        )


        progress_event.additional_properties = d
        return progress_event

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
