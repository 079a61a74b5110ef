from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.case import Case
  from ..models.entry_3_dof_case import Entry3DofCase
  from ..models.grid_sweep import GridSweep
  from ..models.threshold_sweep import ThresholdSweep





T = TypeVar("T", bound="StudyRequest")



@_attrs_define
class StudyRequest:
    """ 
        Attributes:
            base_case (Case | Entry3DofCase): A case of either format, told apart by its `problem`.
            sweep (GridSweep | ThresholdSweep):
            name (str | Unset): A job's or a study's name; at most 200 characters, no NUL (422 naming `name`).
     """

    base_case: Case | Entry3DofCase
    sweep: GridSweep | ThresholdSweep
    name: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.grid_sweep import GridSweep # noqa: PLC0415
        from ..models.threshold_sweep import ThresholdSweep # noqa: PLC0415
        base_case: dict[str, Any]
        if isinstance(self.base_case, Case):
            base_case = self.base_case.to_dict()
        else:
            base_case = self.base_case.to_dict()


        sweep: dict[str, Any]
        if isinstance(self.sweep, GridSweep):
            sweep = self.sweep.to_dict()
        else:
            sweep = self.sweep.to_dict()


        name = self.name


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "base_case": base_case,
            "sweep": sweep,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.case import Case # noqa: PLC0415
        from ..models.entry_3_dof_case import Entry3DofCase # noqa: PLC0415
        from ..models.grid_sweep import GridSweep # noqa: PLC0415
        from ..models.threshold_sweep import ThresholdSweep # noqa: PLC0415
        d = dict(src_dict)
        def _parse_base_case(data: object) -> Case | Entry3DofCase:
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

        base_case = _parse_base_case(d.pop("base_case"))


        def _parse_sweep(data: object) -> GridSweep | ThresholdSweep:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                sweep_type_0 = GridSweep.from_dict(data)



                return sweep_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            sweep_type_1 = ThresholdSweep.from_dict(data)



            return sweep_type_1

        sweep = _parse_sweep(d.pop("sweep"))


        name = d.pop("name", UNSET)

        study_request = cls(
            base_case=base_case,
            sweep=sweep,
            name=name,
        )


        study_request.additional_properties = d
        return study_request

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
