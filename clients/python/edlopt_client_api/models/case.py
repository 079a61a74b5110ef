from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.case_problem import CaseProblem
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.case_constraints import CaseConstraints
  from ..models.case_control import CaseControl
  from ..models.case_design import CaseDesign
  from ..models.case_solver import CaseSolver
  from ..models.case_vehicle import CaseVehicle
  from ..models.case_warm_start import CaseWarmStart
  from ..models.case_wind import CaseWind
  from ..models.state import State





T = TypeVar("T", bound="Case")



@_attrs_define
class Case:
    """ A case (docs/cases.md). Unknown fields are refused.

        Attributes:
            problem (CaseProblem):
            landing (State):
            entry (State):
            name (str | Unset): A job's or a study's name; at most 200 characters, no NUL (422 naming `name`).
            vehicle (CaseVehicle | Unset):
            design (CaseDesign | Unset):
            control (CaseControl | Unset): At least one of the schedules; throttle and thrust_direction_deg only on a
                glide_parachute_powered case.
            wind (CaseWind | Unset):
            constraints (CaseConstraints | Unset):
            solver (CaseSolver | Unset):
            warm_start (CaseWarmStart | Unset): Start from that finished job's design and angle-of-attack history (wind-
                independent; the built-in guess with that design if it leaves the model). 422 on `warm_start.job_id` if the job
                does not exist, has no result, is still queued or running, ended `out_of_model` or `failed`, or ended before its
                first iteration without a pre-solve (its result is the initial guess).
     """

    problem: CaseProblem
    landing: State
    entry: State
    name: str | Unset = UNSET
    vehicle: CaseVehicle | Unset = UNSET
    design: CaseDesign | Unset = UNSET
    control: CaseControl | Unset = UNSET
    wind: CaseWind | Unset = UNSET
    constraints: CaseConstraints | Unset = UNSET
    solver: CaseSolver | Unset = UNSET
    warm_start: CaseWarmStart | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.case_constraints import CaseConstraints # noqa: PLC0415
        from ..models.case_control import CaseControl # noqa: PLC0415
        from ..models.case_design import CaseDesign # noqa: PLC0415
        from ..models.case_solver import CaseSolver # noqa: PLC0415
        from ..models.case_vehicle import CaseVehicle # noqa: PLC0415
        from ..models.case_warm_start import CaseWarmStart # noqa: PLC0415
        from ..models.case_wind import CaseWind # noqa: PLC0415
        from ..models.state import State # noqa: PLC0415
        problem = self.problem.value

        landing = self.landing.to_dict()

        entry = self.entry.to_dict()

        name = self.name

        vehicle: dict[str, Any] | Unset = UNSET
        if not isinstance(self.vehicle, Unset):
            vehicle = self.vehicle.to_dict()

        design: dict[str, Any] | Unset = UNSET
        if not isinstance(self.design, Unset):
            design = self.design.to_dict()

        control: dict[str, Any] | Unset = UNSET
        if not isinstance(self.control, Unset):
            control = self.control.to_dict()

        wind: dict[str, Any] | Unset = UNSET
        if not isinstance(self.wind, Unset):
            wind = self.wind.to_dict()

        constraints: dict[str, Any] | Unset = UNSET
        if not isinstance(self.constraints, Unset):
            constraints = self.constraints.to_dict()

        solver: dict[str, Any] | Unset = UNSET
        if not isinstance(self.solver, Unset):
            solver = self.solver.to_dict()

        warm_start: dict[str, Any] | Unset = UNSET
        if not isinstance(self.warm_start, Unset):
            warm_start = self.warm_start.to_dict()


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "problem": problem,
            "landing": landing,
            "entry": entry,
        })
        if name is not UNSET:
            field_dict["name"] = name
        if vehicle is not UNSET:
            field_dict["vehicle"] = vehicle
        if design is not UNSET:
            field_dict["design"] = design
        if control is not UNSET:
            field_dict["control"] = control
        if wind is not UNSET:
            field_dict["wind"] = wind
        if constraints is not UNSET:
            field_dict["constraints"] = constraints
        if solver is not UNSET:
            field_dict["solver"] = solver
        if warm_start is not UNSET:
            field_dict["warm_start"] = warm_start

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case_constraints import CaseConstraints # noqa: PLC0415
        from ..models.case_control import CaseControl # noqa: PLC0415
        from ..models.case_design import CaseDesign # noqa: PLC0415
        from ..models.case_solver import CaseSolver # noqa: PLC0415
        from ..models.case_vehicle import CaseVehicle # noqa: PLC0415
        from ..models.case_warm_start import CaseWarmStart # noqa: PLC0415
        from ..models.case_wind import CaseWind # noqa: PLC0415
        from ..models.state import State # noqa: PLC0415
        d = dict(src_dict)
        problem = CaseProblem(d.pop("problem"))




        landing = State.from_dict(d.pop("landing"))




        entry = State.from_dict(d.pop("entry"))




        name = d.pop("name", UNSET)

        _vehicle = d.pop("vehicle", UNSET)
        vehicle: CaseVehicle | Unset
        if isinstance(_vehicle,  Unset):
            vehicle = UNSET
        else:
            vehicle = CaseVehicle.from_dict(_vehicle)




        _design = d.pop("design", UNSET)
        design: CaseDesign | Unset
        if isinstance(_design,  Unset):
            design = UNSET
        else:
            design = CaseDesign.from_dict(_design)




        _control = d.pop("control", UNSET)
        control: CaseControl | Unset
        if isinstance(_control,  Unset):
            control = UNSET
        else:
            control = CaseControl.from_dict(_control)




        _wind = d.pop("wind", UNSET)
        wind: CaseWind | Unset
        if isinstance(_wind,  Unset):
            wind = UNSET
        else:
            wind = CaseWind.from_dict(_wind)




        _constraints = d.pop("constraints", UNSET)
        constraints: CaseConstraints | Unset
        if isinstance(_constraints,  Unset):
            constraints = UNSET
        else:
            constraints = CaseConstraints.from_dict(_constraints)




        _solver = d.pop("solver", UNSET)
        solver: CaseSolver | Unset
        if isinstance(_solver,  Unset):
            solver = UNSET
        else:
            solver = CaseSolver.from_dict(_solver)




        _warm_start = d.pop("warm_start", UNSET)
        warm_start: CaseWarmStart | Unset
        if isinstance(_warm_start,  Unset):
            warm_start = UNSET
        else:
            warm_start = CaseWarmStart.from_dict(_warm_start)




        case = cls(
            problem=problem,
            landing=landing,
            entry=entry,
            name=name,
            vehicle=vehicle,
            design=design,
            control=control,
            wind=wind,
            constraints=constraints,
            solver=solver,
            warm_start=warm_start,
        )

        return case

