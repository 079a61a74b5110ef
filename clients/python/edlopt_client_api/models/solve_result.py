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
  from ..models.control_grid import ControlGrid
  from ..models.design import Design
  from ..models.path_bound_report import PathBoundReport
  from ..models.q_bound_report import QBoundReport
  from ..models.result_summary_active_bounds import ResultSummaryActiveBounds
  from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation
  from ..models.result_summary_mass_kg import ResultSummaryMassKg
  from ..models.result_summary_solver import ResultSummarySolver
  from ..models.trajectory import Trajectory





T = TypeVar("T", bound="SolveResult")



@_attrs_define
class SolveResult:
    """ 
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
            trajectory (Trajectory): Every integration grid point from landing (t = 0) back to entry.
            presolve_iterations (int | Unset): iterations of the pre-solves before `iterations` began (stored and streamed
                too, each with its `stage`) (a tight alpha box relaxed to the thesis box of its problem; a fine-stepped case
                first without its Q bounds at the coarse step, then, with Q bounds, bounded at the coarse step, else unbounded
                at its own step); 0 from a warm start. docs/algorithm.md §8.
            max_heat_rate_w_m2 (float | None | Unset): peak Sutton–Graves stagnation-point heat rate (W/m^2); null in
                results stored before it existed
            heat_load_j_m2 (float | None | Unset): its integral over the flight (J/m^2)
            max_load_g (float | None | Unset): peak sensed aerodynamic load (Earth g)
            active_bounds (ResultSummaryActiveBounds | Unset):
            q_bound (QBoundReport | Unset): Present when the case has a dynamic-pressure bound. How it was enforced and what
                that found.
            heat_rate_bound (PathBoundReport | Unset): Present when the case has a heat-rate (heat_rate_bound) or load
                (load_bound) bound. As QBoundReport, in the quantity's unit.
            load_bound (PathBoundReport | Unset): Present when the case has a heat-rate (heat_rate_bound) or load
                (load_bound) bound. As QBoundReport, in the quantity's unit.
            control_grid (ControlGrid | Unset): The control flown on the integration grid (s_n = n step_s before landing);
                with the design, all a re-flight needs. Absent when the first guess left the model, and in results stored before
                it existed.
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
    trajectory: Trajectory
    presolve_iterations: int | Unset = UNSET
    max_heat_rate_w_m2: float | None | Unset = UNSET
    heat_load_j_m2: float | None | Unset = UNSET
    max_load_g: float | None | Unset = UNSET
    active_bounds: ResultSummaryActiveBounds | Unset = UNSET
    q_bound: QBoundReport | Unset = UNSET
    heat_rate_bound: PathBoundReport | Unset = UNSET
    load_bound: PathBoundReport | Unset = UNSET
    control_grid: ControlGrid | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.control_grid import ControlGrid # noqa: PLC0415
        from ..models.design import Design # noqa: PLC0415
        from ..models.path_bound_report import PathBoundReport # noqa: PLC0415
        from ..models.q_bound_report import QBoundReport # noqa: PLC0415
        from ..models.result_summary_active_bounds import ResultSummaryActiveBounds # noqa: PLC0415
        from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation # noqa: PLC0415
        from ..models.result_summary_mass_kg import ResultSummaryMassKg # noqa: PLC0415
        from ..models.result_summary_solver import ResultSummarySolver # noqa: PLC0415
        from ..models.trajectory import Trajectory # noqa: PLC0415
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

        trajectory = self.trajectory.to_dict()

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

        q_bound: dict[str, Any] | Unset = UNSET
        if not isinstance(self.q_bound, Unset):
            q_bound = self.q_bound.to_dict()

        heat_rate_bound: dict[str, Any] | Unset = UNSET
        if not isinstance(self.heat_rate_bound, Unset):
            heat_rate_bound = self.heat_rate_bound.to_dict()

        load_bound: dict[str, Any] | Unset = UNSET
        if not isinstance(self.load_bound, Unset):
            load_bound = self.load_bound.to_dict()

        control_grid: dict[str, Any] | Unset = UNSET
        if not isinstance(self.control_grid, Unset):
            control_grid = self.control_grid.to_dict()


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
            "trajectory": trajectory,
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
        if q_bound is not UNSET:
            field_dict["q_bound"] = q_bound
        if heat_rate_bound is not UNSET:
            field_dict["heat_rate_bound"] = heat_rate_bound
        if load_bound is not UNSET:
            field_dict["load_bound"] = load_bound
        if control_grid is not UNSET:
            field_dict["control_grid"] = control_grid

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.control_grid import ControlGrid # noqa: PLC0415
        from ..models.design import Design # noqa: PLC0415
        from ..models.path_bound_report import PathBoundReport # noqa: PLC0415
        from ..models.q_bound_report import QBoundReport # noqa: PLC0415
        from ..models.result_summary_active_bounds import ResultSummaryActiveBounds # noqa: PLC0415
        from ..models.result_summary_constraint_violation import ResultSummaryConstraintViolation # noqa: PLC0415
        from ..models.result_summary_mass_kg import ResultSummaryMassKg # noqa: PLC0415
        from ..models.result_summary_solver import ResultSummarySolver # noqa: PLC0415
        from ..models.trajectory import Trajectory # noqa: PLC0415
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




        trajectory = Trajectory.from_dict(d.pop("trajectory"))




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




        _q_bound = d.pop("q_bound", UNSET)
        q_bound: QBoundReport | Unset
        if isinstance(_q_bound,  Unset):
            q_bound = UNSET
        else:
            q_bound = QBoundReport.from_dict(_q_bound)




        _heat_rate_bound = d.pop("heat_rate_bound", UNSET)
        heat_rate_bound: PathBoundReport | Unset
        if isinstance(_heat_rate_bound,  Unset):
            heat_rate_bound = UNSET
        else:
            heat_rate_bound = PathBoundReport.from_dict(_heat_rate_bound)




        _load_bound = d.pop("load_bound", UNSET)
        load_bound: PathBoundReport | Unset
        if isinstance(_load_bound,  Unset):
            load_bound = UNSET
        else:
            load_bound = PathBoundReport.from_dict(_load_bound)




        _control_grid = d.pop("control_grid", UNSET)
        control_grid: ControlGrid | Unset
        if isinstance(_control_grid,  Unset):
            control_grid = UNSET
        else:
            control_grid = ControlGrid.from_dict(_control_grid)




        solve_result = cls(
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
            trajectory=trajectory,
            presolve_iterations=presolve_iterations,
            max_heat_rate_w_m2=max_heat_rate_w_m2,
            heat_load_j_m2=heat_load_j_m2,
            max_load_g=max_load_g,
            active_bounds=active_bounds,
            q_bound=q_bound,
            heat_rate_bound=heat_rate_bound,
            load_bound=load_bound,
            control_grid=control_grid,
        )


        solve_result.additional_properties = d
        return solve_result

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
