from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.entry_path_bound import EntryPathBound
  from ..models.entry_state_out import EntryStateOut
  from ..models.entry_terminal_miss import EntryTerminalMiss





T = TypeVar("T", bound="EntryResultSummaryReflight")



@_attrs_define
class EntryResultSummaryReflight:
    """ The solution flown again at half the step.

        Attributes:
            step_s (float):
            final_time_s (float | None):
            final_state (EntryStateOut | None):
            terminal (list[EntryTerminalMiss]):
            path_bounds (list[EntryPathBound]):
            meets_constraints (bool):
            error (str | Unset):
     """

    step_s: float
    final_time_s: float | None
    final_state: EntryStateOut | None
    terminal: list[EntryTerminalMiss]
    path_bounds: list[EntryPathBound]
    meets_constraints: bool
    error: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        from ..models.entry_path_bound import EntryPathBound # noqa: PLC0415
        from ..models.entry_state_out import EntryStateOut # noqa: PLC0415
        from ..models.entry_terminal_miss import EntryTerminalMiss # noqa: PLC0415
        step_s = self.step_s

        final_time_s: float | None
        final_time_s = self.final_time_s

        final_state: dict[str, Any] | None
        if isinstance(self.final_state, EntryStateOut):
            final_state = self.final_state.to_dict()
        else:
            final_state = self.final_state

        terminal = []
        for terminal_item_data in self.terminal:
            terminal_item = terminal_item_data.to_dict()
            terminal.append(terminal_item)



        path_bounds = []
        for path_bounds_item_data in self.path_bounds:
            path_bounds_item = path_bounds_item_data.to_dict()
            path_bounds.append(path_bounds_item)



        meets_constraints = self.meets_constraints

        error = self.error


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
            "step_s": step_s,
            "final_time_s": final_time_s,
            "final_state": final_state,
            "terminal": terminal,
            "path_bounds": path_bounds,
            "meets_constraints": meets_constraints,
        })
        if error is not UNSET:
            field_dict["error"] = error

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.entry_path_bound import EntryPathBound # noqa: PLC0415
        from ..models.entry_state_out import EntryStateOut # noqa: PLC0415
        from ..models.entry_terminal_miss import EntryTerminalMiss # noqa: PLC0415
        d = dict(src_dict)
        step_s = d.pop("step_s")

        def _parse_final_time_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        final_time_s = _parse_final_time_s(d.pop("final_time_s"))


        def _parse_final_state(data: object) -> EntryStateOut | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                final_state_type_0 = EntryStateOut.from_dict(data)



                return final_state_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EntryStateOut | None, data)

        final_state = _parse_final_state(d.pop("final_state"))


        terminal = []
        _terminal = d.pop("terminal")
        for terminal_item_data in (_terminal):
            terminal_item = EntryTerminalMiss.from_dict(terminal_item_data)



            terminal.append(terminal_item)


        path_bounds = []
        _path_bounds = d.pop("path_bounds")
        for path_bounds_item_data in (_path_bounds):
            path_bounds_item = EntryPathBound.from_dict(path_bounds_item_data)



            path_bounds.append(path_bounds_item)


        meets_constraints = d.pop("meets_constraints")

        error = d.pop("error", UNSET)

        entry_result_summary_reflight = cls(
            step_s=step_s,
            final_time_s=final_time_s,
            final_state=final_state,
            terminal=terminal,
            path_bounds=path_bounds,
            meets_constraints=meets_constraints,
            error=error,
        )


        entry_result_summary_reflight.additional_properties = d
        return entry_result_summary_reflight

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
