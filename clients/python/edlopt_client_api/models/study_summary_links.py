from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="StudySummaryLinks")



@_attrs_define
class StudySummaryLinks:
    """ 
        Attributes:
            self_ (str | Unset):
            results (str | Unset):
            events (str | Unset):
            cancel (str | Unset):
            history (str | Unset):
            jobs (str | Unset):
            dashboard (str | Unset):
     """

    self_: str | Unset = UNSET
    results: str | Unset = UNSET
    events: str | Unset = UNSET
    cancel: str | Unset = UNSET
    history: str | Unset = UNSET
    jobs: str | Unset = UNSET
    dashboard: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)





    def to_dict(self) -> dict[str, Any]:
        self_ = self.self_

        results = self.results

        events = self.events

        cancel = self.cancel

        history = self.history

        jobs = self.jobs

        dashboard = self.dashboard


        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update({
        })
        if self_ is not UNSET:
            field_dict["self"] = self_
        if results is not UNSET:
            field_dict["results"] = results
        if events is not UNSET:
            field_dict["events"] = events
        if cancel is not UNSET:
            field_dict["cancel"] = cancel
        if history is not UNSET:
            field_dict["history"] = history
        if jobs is not UNSET:
            field_dict["jobs"] = jobs
        if dashboard is not UNSET:
            field_dict["dashboard"] = dashboard

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        self_ = d.pop("self", UNSET)

        results = d.pop("results", UNSET)

        events = d.pop("events", UNSET)

        cancel = d.pop("cancel", UNSET)

        history = d.pop("history", UNSET)

        jobs = d.pop("jobs", UNSET)

        dashboard = d.pop("dashboard", UNSET)

        study_summary_links = cls(
            self_=self_,
            results=results,
            events=events,
            cancel=cancel,
            history=history,
            jobs=jobs,
            dashboard=dashboard,
        )


        study_summary_links.additional_properties = d
        return study_summary_links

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
