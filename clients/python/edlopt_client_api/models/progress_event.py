from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.progress_event_phase import ProgressEventPhase
from ..models.progress_event_stage import ProgressEventStage
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.design import Design
  from ..models.entry_iteration import EntryIteration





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
            design (Design | None): The iterate's design; null for an `entry_3dof` job (so are `mass_kg`, `penalty`, `gamma`
                and `max_q_pa`).
            max_q_pa (float | None):
            phase (ProgressEventPhase):
            entry (EntryIteration | Unset): An `entry_3dof` iteration's own fields (absent for planar jobs). Its shared
                fields: `cost` the SQP's minimised value (the scaled objective with the regulariser and the augmented-Lagrangian
                terms), `psi_norm` the largest terminal miss in tolerances, `step_scale` the line search's step.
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
    design: Design | None
    max_q_pa: float | None
    phase: ProgressEventPhase
    entry: EntryIteration | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.design import Design # noqa: PLC0415
        from ..models.entry_iteration import EntryIteration # noqa: PLC0415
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

        design: dict[str, Any] | None
        if isinstance(self.design, Design):
            design = self.design.to_dict()
        else:
            design = self.design

        max_q_pa: float | None
        max_q_pa = self.max_q_pa

        phase = self.phase.value

        entry: dict[str, Any] | Unset = UNSET
        if not isinstance(self.entry, Unset):
            entry = self.entry.to_dict()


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
        if entry is not UNSET:
            field_dict["entry"] = entry

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design import Design # noqa: PLC0415
        from ..models.entry_iteration import EntryIteration # noqa: PLC0415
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


        def _parse_design(data: object) -> Design | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_type_0 = Design.from_dict(data)



                return design_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Design | None, data)

        design = _parse_design(d.pop("design"))


        def _parse_max_q_pa(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_q_pa = _parse_max_q_pa(d.pop("max_q_pa"))


        phase = ProgressEventPhase(d.pop("phase"))




        _entry = d.pop("entry", UNSET)
        entry: EntryIteration | Unset
        if isinstance(_entry,  Unset):
            entry = UNSET
        else:
            entry = EntryIteration.from_dict(_entry)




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
            entry=entry,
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
