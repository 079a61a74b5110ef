from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.job_status import JobStatus
from ..models.job_summary_problem import JobSummaryProblem
from ..models.solve_phase import SolvePhase
from ..types import UNSET, Unset
from typing import cast
from uuid import UUID
import datetime

if TYPE_CHECKING:
  from ..models.case import Case
  from ..models.entry_3_dof_case import Entry3DofCase
  from ..models.entry_result_summary import EntryResultSummary
  from ..models.links import Links
  from ..models.progress import Progress
  from ..models.result_summary import ResultSummary
  from ..models.source import Source





T = TypeVar("T", bound="JobDetail")



@_attrs_define
class JobDetail:
    """ 
        Attributes:
            owner (str): Name of the token that submitted (or imported) it; `local` without auth.
            tags (list[str]):
            annotation_version (int): Incremented by every change of tags or note.
            id (UUID):
            name (str):
            problem (JobSummaryProblem):
            status (JobStatus):
            created_at (datetime.datetime):
            started_at (datetime.datetime | None): Start of the latest attempt.
            finished_at (datetime.datetime | None):
            progress (None | Progress):
            phase (None | SolvePhase): Where a running job's solve is; null unless the job is running.
            mass_kg (float | None): Final total mass (kg).
            max_q_pa (float | None): Final maximum dynamic pressure (Pa).
            objective_value (float | None): A finished `entry_3dof` job's objective value, in its result's `objective_unit`;
                null for planar jobs, whose objective is `mass_kg`.
            note (str): Markdown note.
            source (None | Source): For an imported job, where it came from.
            case (Case | Entry3DofCase): A case of either format, told apart by its `problem`.
            result_summary (EntryResultSummary | None | ResultSummary): The result without its series, or null.
            error (None | str): Why a `failed` job has no result (e.g. a solver panic).
            attempts (int): Times a worker started this job (more than 1 after a restart).
            links (Links):
            study_id (None | str | Unset): The study this job is a point of (issue 14), else null.
            study_index (int | None | Unset): Its point index in that study.
     """

    owner: str
    tags: list[str]
    annotation_version: int
    id: UUID
    name: str
    problem: JobSummaryProblem
    status: JobStatus
    created_at: datetime.datetime
    started_at: datetime.datetime | None
    finished_at: datetime.datetime | None
    progress: None | Progress
    phase: None | SolvePhase
    mass_kg: float | None
    max_q_pa: float | None
    objective_value: float | None
    note: str
    source: None | Source
    case: Case | Entry3DofCase
    result_summary: EntryResultSummary | None | ResultSummary
    error: None | str
    attempts: int
    links: Links
    study_id: None | str | Unset = UNSET
    study_index: int | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.entry_result_summary import EntryResultSummary # noqa: PLC0415
        from ..models.links import Links # noqa: PLC0415
        from ..models.progress import Progress # noqa: PLC0415
        from ..models.result_summary import ResultSummary # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        owner = self.owner

        tags = self.tags



        annotation_version = self.annotation_version

        id = str(self.id)

        name = self.name

        problem = self.problem.value

        status = self.status.value

        created_at = self.created_at.isoformat()

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        progress: dict[str, Any] | None
        if isinstance(self.progress, Progress):
            progress = self.progress.to_dict()
        else:
            progress = self.progress

        phase: None | str
        if isinstance(self.phase, SolvePhase):
            phase = self.phase.value
        else:
            phase = self.phase

        mass_kg: float | None
        mass_kg = self.mass_kg

        max_q_pa: float | None
        max_q_pa = self.max_q_pa

        objective_value: float | None
        objective_value = self.objective_value

        note = self.note

        source: dict[str, Any] | None
        if isinstance(self.source, Source):
            source = self.source.to_dict()
        else:
            source = self.source

        case: dict[str, Any]
        if isinstance(self.case, Case):
            case = self.case.to_dict()
        else:
            case = self.case.to_dict()


        result_summary: dict[str, Any] | None
        if isinstance(self.result_summary, ResultSummary):
            result_summary = self.result_summary.to_dict()
        elif isinstance(self.result_summary, EntryResultSummary):
            result_summary = self.result_summary.to_dict()
        else:
            result_summary = self.result_summary

        error: None | str
        error = self.error

        attempts = self.attempts

        links = self.links.to_dict()

        study_id: None | str | Unset
        if isinstance(self.study_id, Unset):
            study_id = UNSET
        else:
            study_id = self.study_id

        study_index: int | None | Unset
        if isinstance(self.study_index, Unset):
            study_index = UNSET
        else:
            study_index = self.study_index


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "owner": owner,
            "tags": tags,
            "annotation_version": annotation_version,
            "id": id,
            "name": name,
            "problem": problem,
            "status": status,
            "created_at": created_at,
            "started_at": started_at,
            "finished_at": finished_at,
            "progress": progress,
            "phase": phase,
            "mass_kg": mass_kg,
            "max_q_pa": max_q_pa,
            "objective_value": objective_value,
            "note": note,
            "source": source,
            "case": case,
            "result_summary": result_summary,
            "error": error,
            "attempts": attempts,
            "links": links,
        })
        if study_id is not UNSET:
            field_dict["study_id"] = study_id
        if study_index is not UNSET:
            field_dict["study_index"] = study_index

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.entry_result_summary import EntryResultSummary # noqa: PLC0415
        from ..models.links import Links # noqa: PLC0415
        from ..models.progress import Progress # noqa: PLC0415
        from ..models.result_summary import ResultSummary # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        d = dict(src_dict)
        owner = d.pop("owner")

        tags = cast(list[str], d.pop("tags"))


        annotation_version = d.pop("annotation_version")

        id = UUID(d.pop("id"))




        name = d.pop("name")

        problem = JobSummaryProblem(d.pop("problem"))




        status = JobStatus(d.pop("status"))




        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))




        def _parse_started_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                started_at_type_0 = datetime.datetime.fromisoformat(data)



                return started_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        started_at = _parse_started_at(d.pop("started_at"))


        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)



                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))


        def _parse_progress(data: object) -> None | Progress:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                progress_type_0 = Progress.from_dict(data)



                return progress_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Progress, data)

        progress = _parse_progress(d.pop("progress"))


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


        def _parse_objective_value(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        objective_value = _parse_objective_value(d.pop("objective_value"))


        note = d.pop("note")

        def _parse_source(data: object) -> None | Source:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                source_type_0 = Source.from_dict(data)



                return source_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Source, data)

        source = _parse_source(d.pop("source"))


        def _parse_case(data: object) -> Case | Entry3DofCase:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_any_case_type_0 = Case.from_dict(data)



                return componentsschemas_any_case_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_any_case_type_1 = Entry3DofCase.from_dict(data)



            return componentsschemas_any_case_type_1

        case = _parse_case(d.pop("case"))


        def _parse_result_summary(data: object) -> EntryResultSummary | None | ResultSummary:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_summary_type_0 = ResultSummary.from_dict(data)



                return result_summary_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                result_summary_type_1 = EntryResultSummary.from_dict(data)



                return result_summary_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EntryResultSummary | None | ResultSummary, data)

        result_summary = _parse_result_summary(d.pop("result_summary"))


        def _parse_error(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        error = _parse_error(d.pop("error"))


        attempts = d.pop("attempts")

        links = Links.from_dict(d.pop("links"))




        def _parse_study_id(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        study_id = _parse_study_id(d.pop("study_id", UNSET))


        def _parse_study_index(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        study_index = _parse_study_index(d.pop("study_index", UNSET))


        job_detail = cls(
            owner=owner,
            tags=tags,
            annotation_version=annotation_version,
            id=id,
            name=name,
            problem=problem,
            status=status,
            created_at=created_at,
            started_at=started_at,
            finished_at=finished_at,
            progress=progress,
            phase=phase,
            mass_kg=mass_kg,
            max_q_pa=max_q_pa,
            objective_value=objective_value,
            note=note,
            source=source,
            case=case,
            result_summary=result_summary,
            error=error,
            attempts=attempts,
            links=links,
            study_id=study_id,
            study_index=study_index,
        )


        job_detail.additional_properties = d
        return job_detail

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
