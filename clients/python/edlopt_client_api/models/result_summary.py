from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_status import JobStatus
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.design import Design
  from ..models.result_summary_active_bounds import ResultSummaryActiveBounds
  from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation
  from ..models.result_summary_mass_kg import ResultSummaryMassKg
  from ..models.result_summary_solver import ResultSummarySolver





T = TypeVar("T", bound="ResultSummary")



@_attrs_define
class ResultSummary:
    """ The result without its series (`trajectory`, `control_grid`). Non-finite numbers are null.

        Attributes:
            status (JobStatus):
            stop_reason (str):
            iterations (int):
            design (Design):
            mass_kg (ResultSummaryMassKg):
            cost (float | None):
            penalty (float | None):
            gamma (float | None):
            constraint_violation (ResultSummaryConstraintViolation):
            max_q_pa (float | None):
            flight_time_s (float | None):
            solver (ResultSummarySolver):
            presolve_iterations (int | Unset): iterations of the pre-solves before `iterations` began (stored and streamed
                too, each with its `stage`) (a tight alpha box relaxed to the thesis box of its problem; a fine-stepped case
                first without its Q bounds at the coarse step, then, with Q bounds, bounded at the coarse step, else unbounded
                at its own step); 0 from a warm start. docs/algorithm.md §8.
            max_heat_rate_w_m2 (float | None | Unset): peak Sutton–Graves stagnation-point heat rate (W/m^2); null in
                results stored before it existed
            heat_load_j_m2 (float | None | Unset): its integral over the flight (J/m^2)
            max_load_g (float | None | Unset): peak sensed aerodynamic load (Earth g)
            active_bounds (ResultSummaryActiveBounds | Unset):
     """

    status: JobStatus
    stop_reason: str
    iterations: int
    design: Design
    mass_kg: ResultSummaryMassKg
    cost: float | None
    penalty: float | None
    gamma: float | None
    constraint_violation: ResultSummaryConstraintViolation
    max_q_pa: float | None
    flight_time_s: float | None
    solver: ResultSummarySolver
    presolve_iterations: int | Unset = UNSET
    max_heat_rate_w_m2: float | None | Unset = UNSET
    heat_load_j_m2: float | None | Unset = UNSET
    max_load_g: float | None | Unset = UNSET
    active_bounds: ResultSummaryActiveBounds | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.design import Design # noqa: PLC0415
        from ..models.result_summary_active_bounds import ResultSummaryActiveBounds # noqa: PLC0415
        from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation # noqa: PLC0415
        from ..models.result_summary_mass_kg import ResultSummaryMassKg # noqa: PLC0415
        from ..models.result_summary_solver import ResultSummarySolver # noqa: PLC0415
        status = self.status.value

        stop_reason = self.stop_reason

        iterations = self.iterations

        design = self.design.to_dict()

        mass_kg = self.mass_kg.to_dict()

        cost: float | None
        cost = self.cost

        penalty: float | None
        penalty = self.penalty

        gamma: float | None
        gamma = self.gamma

        constraint_violation = self.constraint_violation.to_dict()

        max_q_pa: float | None
        max_q_pa = self.max_q_pa

        flight_time_s: float | None
        flight_time_s = self.flight_time_s

        solver = self.solver.to_dict()

        presolve_iterations = self.presolve_iterations

        max_heat_rate_w_m2: float | None | Unset
        if isinstance(self.max_heat_rate_w_m2, Unset):
            max_heat_rate_w_m2 = UNSET
        else:
            max_heat_rate_w_m2 = self.max_heat_rate_w_m2

        heat_load_j_m2: float | None | Unset
        if isinstance(self.heat_load_j_m2, Unset):
            heat_load_j_m2 = UNSET
        else:
            heat_load_j_m2 = self.heat_load_j_m2

        max_load_g: float | None | Unset
        if isinstance(self.max_load_g, Unset):
            max_load_g = UNSET
        else:
            max_load_g = self.max_load_g

        active_bounds: dict[str, Any] | Unset = UNSET
        if not isinstance(self.active_bounds, Unset):
            active_bounds = self.active_bounds.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "status": status,
            "stop_reason": stop_reason,
            "iterations": iterations,
            "design": design,
            "mass_kg": mass_kg,
            "cost": cost,
            "penalty": penalty,
            "gamma": gamma,
            "constraint_violation": constraint_violation,
            "max_q_pa": max_q_pa,
            "flight_time_s": flight_time_s,
            "solver": solver,
        })
        if presolve_iterations is not UNSET:
            field_dict["presolve_iterations"] = presolve_iterations
        if max_heat_rate_w_m2 is not UNSET:
            field_dict["max_heat_rate_w_m2"] = max_heat_rate_w_m2
        if heat_load_j_m2 is not UNSET:
            field_dict["heat_load_j_m2"] = heat_load_j_m2
        if max_load_g is not UNSET:
            field_dict["max_load_g"] = max_load_g
        if active_bounds is not UNSET:
            field_dict["active_bounds"] = active_bounds

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design import Design # noqa: PLC0415
        from ..models.result_summary_active_bounds import ResultSummaryActiveBounds # noqa: PLC0415
        from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation # noqa: PLC0415
        from ..models.result_summary_mass_kg import ResultSummaryMassKg # noqa: PLC0415
        from ..models.result_summary_solver import ResultSummarySolver # noqa: PLC0415
        d = dict(src_dict)
        status = JobStatus(d.pop("status"))




        stop_reason = d.pop("stop_reason")

        iterations = d.pop("iterations")

        design = Design.from_dict(d.pop("design"))




        mass_kg = ResultSummaryMassKg.from_dict(d.pop("mass_kg"))




        def _parse_cost(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        cost = _parse_cost(d.pop("cost"))


        def _parse_penalty(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        penalty = _parse_penalty(d.pop("penalty"))


        def _parse_gamma(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        gamma = _parse_gamma(d.pop("gamma"))


        constraint_violation = ResultSummaryConstraintViolation.from_dict(d.pop("constraint_violation"))




        def _parse_max_q_pa(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        max_q_pa = _parse_max_q_pa(d.pop("max_q_pa"))


        def _parse_flight_time_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        flight_time_s = _parse_flight_time_s(d.pop("flight_time_s"))


        solver = ResultSummarySolver.from_dict(d.pop("solver"))




        presolve_iterations = d.pop("presolve_iterations", UNSET)

        def _parse_max_heat_rate_w_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_heat_rate_w_m2 = _parse_max_heat_rate_w_m2(d.pop("max_heat_rate_w_m2", UNSET))


        def _parse_heat_load_j_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        heat_load_j_m2 = _parse_heat_load_j_m2(d.pop("heat_load_j_m2", UNSET))


        def _parse_max_load_g(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_load_g = _parse_max_load_g(d.pop("max_load_g", UNSET))


        _active_bounds = d.pop("active_bounds", UNSET)
        active_bounds: ResultSummaryActiveBounds | Unset
        if isinstance(_active_bounds,  Unset):
            active_bounds = UNSET
        else:
            active_bounds = ResultSummaryActiveBounds.from_dict(_active_bounds)




        result_summary = cls(
            status=status,
            stop_reason=stop_reason,
            iterations=iterations,
            design=design,
            mass_kg=mass_kg,
            cost=cost,
            penalty=penalty,
            gamma=gamma,
            constraint_violation=constraint_violation,
            max_q_pa=max_q_pa,
            flight_time_s=flight_time_s,
            solver=solver,
            presolve_iterations=presolve_iterations,
            max_heat_rate_w_m2=max_heat_rate_w_m2,
            heat_load_j_m2=heat_load_j_m2,
            max_load_g=max_load_g,
            active_bounds=active_bounds,
        )


        result_summary.additional_properties = d
        return result_summary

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
