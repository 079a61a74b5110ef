from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_status import JobStatus
from ..models.study_point_start import StudyPointStart
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.study_point_design_type_0 import StudyPointDesignType0
  from ..models.study_point_values import StudyPointValues





T = TypeVar("T", bound="StudyPoint")



@_attrs_define
class StudyPoint:
    """ 
        Attributes:
            index (int):
            values (StudyPointValues): Swept path -> value.
            job_id (None | str): The child job (null for a chained point not yet due).
            status (JobStatus):
            iterations (int | None):
            mass_kg (float | None):
            max_q_pa (float | None):
            design (None | StudyPointDesignType0):
            wall_s (float | None): Wall time of the point, start to end, in seconds: the sum over all its attempts (a
                retried chained point: both), whichever one the row reports.
            objective_value (float | Unset): An `entry_3dof` point's objective value (in its result's `objective_unit`);
                absent for planar points and for points without a result.
            attempt_job_ids (list[str] | Unset): Every job the point ran, in order: its own, then its retry from the guess
                where it had one. The CSV's `attempt_job_ids` column holds them `;`-separated.
            start (StudyPointStart | Unset): Threshold studies: how the point started. A chained grid point retried from the
                guess: which of its two attempts the row reports (`job_id` is that attempt's job).
            retry_job_id (str | Unset): A chained grid point that did not end `converged` from its predecessor's answer is
                solved once more from the case's own guess; this is that job (same `study_index`). The row reports the better
                attempt: `converged` over any other status, a success over a failure, then the lighter (`entry_3dof`: the better
                objective value).
     """

    index: int
    values: StudyPointValues
    job_id: None | str
    status: JobStatus
    iterations: int | None
    mass_kg: float | None
    max_q_pa: float | None
    design: None | StudyPointDesignType0
    wall_s: float | None
    objective_value: float | Unset = UNSET
    attempt_job_ids: list[str] | Unset = UNSET
    start: StudyPointStart | Unset = UNSET
    retry_job_id: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.study_point_design_type_0 import StudyPointDesignType0 # noqa: PLC0415
        from ..models.study_point_values import StudyPointValues # noqa: PLC0415
        index = self.index

        values = self.values.to_dict()

        job_id: None | str
        job_id = self.job_id

        status = self.status.value

        iterations: int | None
        iterations = self.iterations

        mass_kg: float | None
        mass_kg = self.mass_kg

        max_q_pa: float | None
        max_q_pa = self.max_q_pa

        design: dict[str, Any] | None
        if isinstance(self.design, StudyPointDesignType0):
            design = self.design.to_dict()
        else:
            design = self.design

        wall_s: float | None
        wall_s = self.wall_s

        objective_value = self.objective_value

        attempt_job_ids: list[str] | Unset = UNSET
        if not isinstance(self.attempt_job_ids, Unset):
            attempt_job_ids = self.attempt_job_ids



        start: str | Unset = UNSET
        if not isinstance(self.start, Unset):
            start = self.start.value


        retry_job_id = self.retry_job_id


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "index": index,
            "values": values,
            "job_id": job_id,
            "status": status,
            "iterations": iterations,
            "mass_kg": mass_kg,
            "max_q_pa": max_q_pa,
            "design": design,
            "wall_s": wall_s,
        })
        if objective_value is not UNSET:
            field_dict["objective_value"] = objective_value
        if attempt_job_ids is not UNSET:
            field_dict["attempt_job_ids"] = attempt_job_ids
        if start is not UNSET:
            field_dict["start"] = start
        if retry_job_id is not UNSET:
            field_dict["retry_job_id"] = retry_job_id

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.study_point_design_type_0 import StudyPointDesignType0 # noqa: PLC0415
        from ..models.study_point_values import StudyPointValues # noqa: PLC0415
        d = dict(src_dict)
        index = d.pop("index")

        values = StudyPointValues.from_dict(d.pop("values"))




        def _parse_job_id(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        job_id = _parse_job_id(d.pop("job_id"))


        status = JobStatus(d.pop("status"))




        def _parse_iterations(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        iterations = _parse_iterations(d.pop("iterations"))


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


        def _parse_design(data: object) -> None | StudyPointDesignType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_type_0 = StudyPointDesignType0.from_dict(data)



                return design_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | StudyPointDesignType0, data)

        design = _parse_design(d.pop("design"))


        def _parse_wall_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        wall_s = _parse_wall_s(d.pop("wall_s"))


        objective_value = d.pop("objective_value", UNSET)

        attempt_job_ids = cast(list[str], d.pop("attempt_job_ids", UNSET))


        _start = d.pop("start", UNSET)
        start: StudyPointStart | Unset
        if isinstance(_start,  Unset):
            start = UNSET
        else:
            start = StudyPointStart(_start)




        retry_job_id = d.pop("retry_job_id", UNSET)

        study_point = cls(
            index=index,
            values=values,
            job_id=job_id,
            status=status,
            iterations=iterations,
            mass_kg=mass_kg,
            max_q_pa=max_q_pa,
            design=design,
            wall_s=wall_s,
            objective_value=objective_value,
            attempt_job_ids=attempt_job_ids,
            start=start,
            retry_job_id=retry_job_id,
        )


        study_point.additional_properties = d
        return study_point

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
