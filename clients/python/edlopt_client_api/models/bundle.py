from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast
import datetime

if TYPE_CHECKING:
  from ..models.case import Case
  from ..models.entry_3_dof_case import Entry3DofCase
  from ..models.entry_result import EntryResult
  from ..models.progress_event import ProgressEvent
  from ..models.solve_result import SolveResult
  from ..models.source import Source





T = TypeVar("T", bound="Bundle")



@_attrs_define
class Bundle:
    """ 
        Attributes:
            format_ (Literal['edlopt-bundle/1']):
            case (Case | Entry3DofCase): A case of either format, told apart by its `problem`.
            result (EntryResult | SolveResult): A job's result, in its problem's format.
            iterations (list[ProgressEvent] | Unset):
            owner (str | Unset):
            tags (list[str] | Unset):
            note (str | Unset):
            created_at (datetime.datetime | Unset):
            finished_at (datetime.datetime | None | Unset):
            source (Source | Unset):
     """

    format_: Literal['edlopt-bundle/1']
    case: Case | Entry3DofCase
    result: EntryResult | SolveResult
    iterations: list[ProgressEvent] | Unset = UNSET
    owner: str | Unset = UNSET
    tags: list[str] | Unset = UNSET
    note: str | Unset = UNSET
    created_at: datetime.datetime | Unset = UNSET
    finished_at: datetime.datetime | None | Unset = UNSET
    source: Source | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.entry_result import EntryResult # noqa: PLC0415
        from ..models.progress_event import ProgressEvent # noqa: PLC0415
        from ..models.solve_result import SolveResult # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        format_ = self.format_

        case: dict[str, Any]
        if isinstance(self.case, Case):
            case = self.case.to_dict()
        else:
            case = self.case.to_dict()


        result: dict[str, Any]
        if isinstance(self.result, SolveResult):
            result = self.result.to_dict()
        else:
            result = self.result.to_dict()


        iterations: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.iterations, Unset):
            iterations = []
            for iterations_item_data in self.iterations:
                iterations_item = iterations_item_data.to_dict()
                iterations.append(iterations_item)



        owner = self.owner

        tags: list[str] | Unset = UNSET
        if not isinstance(self.tags, Unset):
            tags = self.tags



        note = self.note

        created_at: str | Unset = UNSET
        if not isinstance(self.created_at, Unset):
            created_at = self.created_at.isoformat()

        finished_at: None | str | Unset
        if isinstance(self.finished_at, Unset):
            finished_at = UNSET
        elif isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        source: dict[str, Any] | Unset = UNSET
        if not isinstance(self.source, Unset):
            source = self.source.to_dict()


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "format": format_,
            "case": case,
            "result": result,
        })
        if iterations is not UNSET:
            field_dict["iterations"] = iterations
        if owner is not UNSET:
            field_dict["owner"] = owner
        if tags is not UNSET:
            field_dict["tags"] = tags
        if note is not UNSET:
            field_dict["note"] = note
        if created_at is not UNSET:
            field_dict["created_at"] = created_at
        if finished_at is not UNSET:
            field_dict["finished_at"] = finished_at
        if source is not UNSET:
            field_dict["source"] = source

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.entry_result import EntryResult # noqa: PLC0415
        from ..models.progress_event import ProgressEvent # noqa: PLC0415
        from ..models.solve_result import SolveResult # noqa: PLC0415
        from ..models.source import Source # noqa: PLC0415
        d = dict(src_dict)
        format_ = cast(Literal['edlopt-bundle/1'] , d.pop("format"))
        if format_ != 'edlopt-bundle/1':
            raise ValueError(f"format must match const 'edlopt-bundle/1', got '{format_}'")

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


        def _parse_result(data: object) -> EntryResult | SolveResult:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_any_result_type_0 = SolveResult.from_dict(data)



                return componentsschemas_any_result_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_any_result_type_1 = EntryResult.from_dict(data)



            return componentsschemas_any_result_type_1

        result = _parse_result(d.pop("result"))


        _iterations = d.pop("iterations", UNSET)
        iterations: list[ProgressEvent] | Unset = UNSET
        if _iterations is not UNSET:
            iterations = []
            for iterations_item_data in _iterations:
                iterations_item = ProgressEvent.from_dict(iterations_item_data)



                iterations.append(iterations_item)


        owner = d.pop("owner", UNSET)

        tags = cast(list[str], d.pop("tags", UNSET))


        note = d.pop("note", UNSET)

        _created_at = d.pop("created_at", UNSET)
        created_at: datetime.datetime | Unset
        if isinstance(_created_at,  Unset):
            created_at = UNSET
        else:
            created_at = datetime.datetime.fromisoformat(_created_at)




        def _parse_finished_at(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)



                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        finished_at = _parse_finished_at(d.pop("finished_at", UNSET))


        _source = d.pop("source", UNSET)
        source: Source | Unset
        if isinstance(_source,  Unset):
            source = UNSET
        else:
            source = Source.from_dict(_source)




        bundle = cls(
            format_=format_,
            case=case,
            result=result,
            iterations=iterations,
            owner=owner,
            tags=tags,
            note=note,
            created_at=created_at,
            finished_at=finished_at,
            source=source,
        )


        bundle.additional_properties = d
        return bundle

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
