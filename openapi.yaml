openapi: 3.1.0
info:
  title: edlopt job service
  version: 0.1.0
  summary: Optimise a Mars entry vehicle (design, pitch history, trajectory) as queued jobs.
  description: |
    Submit a case (CASES.md), follow its progress over server-sent events,
    fetch the result. Jobs are durable (SQLite): a job is committed before
    its 201, and jobs a dead process left `running` are re-queued at start-up.

    Job statuses: `queued`, `running`, then the result's final status
    (`converged`, `stalled`, `infeasible`, `diverged`, `out_of_model`,
    `cancelled`, `failed`).
  license:
    name: MIT
servers:
  - url: http://127.0.0.1:8080
paths:
  /v1/jobs:
    post:
      operationId: submitJob
      summary: Submit a case; it is queued (FIFO).
      requestBody:
        required: true
        description: A case (CASES.md); at most 1 MiB.
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/Case'
      responses:
        '201':
          description: The job is committed and queued.
          headers:
            Location:
              description: URL of the job.
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobCreated'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '422':
          $ref: '#/components/responses/InvalidCase'
    get:
      operationId: listJobs
      summary: List jobs, newest first.
      parameters:
        - name: status
          in: query
          schema:
            $ref: '#/components/schemas/JobStatus'
        - name: problem
          in: query
          schema:
            type: string
            enum: [glide, glide_parachute]
        - name: name
          in: query
          description: Case-insensitive substring of the job name.
          schema:
            type: string
        - name: study_id
          in: query
          description: Only the child jobs of this study.
          schema:
            type: string
        - name: limit
          in: query
          description: Page size (values above 500 are clamped to 500).
          schema:
            type: integer
            minimum: 0
            maximum: 500
            default: 50
        - name: offset
          in: query
          schema:
            type: integer
            minimum: 0
            default: 0
      responses:
        '200':
          description: A page of jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/InvalidQuery'
  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJob
      summary: A job with its case, progress, timings and result summary.
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobDetail'
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/jobs/{id}/result:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobResult
      summary: The full result (CASES.md), trajectory included.
      responses:
        '200':
          description: The result.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SolveResult'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/NoResult'
  /v1/jobs/{id}/trajectory:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobTrajectory
      summary: The result's trajectory as CSV, one row per integration grid point, landing first.
      responses:
        '200':
          description: 'Columns: t_s,x_m,y_m,vx_mps,vy_mps,theta_deg,alpha_deg,gamma_deg,q_pa,mach,wind_mps,phase'
          content:
            text/csv:
              schema:
                type: string
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/NoResult'
  /v1/jobs/{id}/iterations:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobIterations
      summary: Stored iteration history, paged by iteration number.
      description: |
        Iteration numbers are the order key. A job re-run after a restart
        continues numbering after its last stored iteration.
      parameters:
        - name: after
          in: query
          description: Only iterations with a number greater than this.
          schema:
            type: integer
            minimum: 0
        - name: limit
          in: query
          description: Page size (clamped to 1..10000).
          schema:
            type: integer
            minimum: 1
            maximum: 10000
            default: 1000
        - name: format
          in: query
          schema:
            type: string
            enum: [json, csv]
            default: json
      responses:
        '200':
          description: A page of iterations. For CSV, the next page's `after` is in the `X-Next-After` header when the page is full.
          headers:
            X-Next-After:
              description: (CSV only) `after` of the next page, when this page is full.
              schema:
                type: integer
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/IterationPage'
            text/csv:
              schema:
                type: string
                description: 'Columns: iteration,cost,mass_kg,penalty,psi_norm,gamma,step_scale,cone_half_angle_deg,parachute_diameter_m,switch_time_s,max_q_pa,phase'
        '400':
          $ref: '#/components/responses/InvalidQuery'
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/jobs/{id}/events:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: streamJobEvents
      summary: Server-sent events of a job.
      description: |
        Events (each with a monotone `id`):
        - `status`, data `{"status": ...}`: on connect (the current status) and on each transition;
        - `progress`, data a `ProgressEvent`: coalesced to at most ~10 per second, the latest wins;
        - `done`, data `{"status", "result_summary"}`: the job is over; the stream ends.
        A client connecting after the end gets `done` at once. Reconnecting with
        `Last-Event-ID` replays every stored event after that id (every stored
        iteration, then live). Keep-alive comments are sent every 15 s by default.
      parameters:
        - name: Last-Event-ID
          in: header
          required: false
          description: Resume after this event id.
          schema:
            type: integer
            minimum: 0
      responses:
        '200':
          description: An event stream.
          content:
            text/event-stream:
              schema:
                type: string
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/jobs/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      operationId: cancelJob
      summary: Cancel a job cooperatively.
      description: |
        A queued job is cancelled at once. A running job is asked to stop: its
        solver stops at the next iteration and the job ends `cancelled`, its
        history kept. The response shows the job at the time of the request.
      responses:
        '202':
          description: Cancellation accepted.
          content:
            application/json:
              schema:
                allOf:
                  - $ref: '#/components/schemas/JobSummary'
                  - type: object
                    required: [links]
                    properties:
                      links:
                        $ref: '#/components/schemas/Links'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/AlreadyFinished'
  /v1/studies:
    post:
      operationId: submitStudy
      summary: Submit a study (STUDIES.md) - a grid sweep or a threshold search; its points run as child jobs.
      description: |
        Validated before anything is queued: an unknown or non-numeric path, a
        non-numeric value, an empty `values`, more than 1000 points, or a point
        whose case fails validation is refused with 422 naming the field
        (`sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, ...).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/StudyRequest'
      responses:
        '201':
          description: The study is committed; its first points are queued.
          headers:
            Location:
              description: URL of the study.
              schema:
                type: string
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyDetail'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '422':
          $ref: '#/components/responses/InvalidStudy'
    get:
      operationId: listStudies
      summary: List studies, newest first.
      parameters:
        - name: status
          in: query
          schema:
            $ref: '#/components/schemas/StudyStatus'
        - name: owner
          in: query
          description: Only this owner's studies (every study is `local` until issue 13's owners land).
          schema:
            type: string
        - name: tag
          in: query
          description: Only studies with this tag (studies carry no tags until issue 13; a tag matches none).
          schema:
            type: string
        - name: limit
          in: query
          schema:
            type: integer
            minimum: 0
            maximum: 500
            default: 50
        - name: offset
          in: query
          schema:
            type: integer
            minimum: 0
            default: 0
      responses:
        '200':
          description: A page of studies.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyList'
        '400':
          $ref: '#/components/responses/InvalidQuery'
  /v1/studies/{id}:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      operationId: getStudy
      summary: A study with its points, counts and (threshold studies) threshold.
      responses:
        '200':
          description: The study.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyDetail'
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/studies/{id}/results:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      operationId: getStudyResults
      summary: One row per point, JSON or CSV.
      description: |
        CSV columns: `index`, one column per swept path, `status`, `mass_kg`,
        `cone_half_angle_deg`, `parachute_diameter_m`, `switch_time_s`,
        `max_q_pa`, `iterations`, `wall_s`, `job_id`.
      parameters:
        - name: format
          in: query
          schema:
            type: string
            enum: [json, csv]
            default: json
      responses:
        '200':
          description: The results table.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyResults'
            text/csv:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/InvalidQuery'
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/studies/{id}/events:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    get:
      operationId: studyEvents
      summary: Server-sent events of a study.
      description: |
        Every stored event (ids 1, 2, ... per study), then live ones, ending
        after `done`. Events: `status` (`{"status": ...}`), `point` (a point's
        job finished; data is its results row, a `StudyPoint`), `done`
        (`{"status": ..., "threshold": ...}`). Send `Last-Event-ID` to resume
        after that event.
      parameters:
        - name: Last-Event-ID
          in: header
          schema:
            type: integer
      responses:
        '200':
          description: An SSE stream.
          content:
            text/event-stream:
              schema:
                type: string
        '404':
          $ref: '#/components/responses/NotFound'
  /v1/studies/{id}/cancel:
    parameters:
      - $ref: '#/components/parameters/StudyId'
    post:
      operationId: cancelStudy
      summary: Cancel queued and running points; finished points stay.
      responses:
        '202':
          description: The study is cancelled (running points stop shortly).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyDetail'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/AlreadyFinished'
  /healthz:
    get:
      operationId: health
      summary: Liveness (the database answers).
      responses:
        '200':
          description: Healthy.
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status:
                    const: ok
        '500':
          $ref: '#/components/responses/Internal'
  /openapi.yaml:
    get:
      operationId: openapi
      summary: This document.
      responses:
        '200':
          description: The OpenAPI description.
          content:
            application/yaml:
              schema:
                type: string
components:
  parameters:
    StudyId:
      name: id
      in: path
      required: true
      schema:
        type: string
        format: uuid
    JobId:
      name: id
      in: path
      required: true
      schema:
        type: string
        format: uuid
  responses:
    InvalidStudy:
      description: The study was refused before anything was queued; the body names the field (a dotted path into the request) and the rule.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/InvalidStudyError'
    InvalidCase:
      description: The case was refused; the body names the field and the rule. Malformed JSON is reported with field `(case)` or the JSON path.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/InvalidCaseError'
    PayloadTooLarge:
      description: The body is over 1 MiB.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    InvalidQuery:
      description: A query parameter cannot be used.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    NotFound:
      description: No job with this id (or no such route).
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
    NoResult:
      description: The job has no result (yet); the body gives its status.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/StatusError'
    AlreadyFinished:
      description: The job is already finished; the body gives its status.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/StatusError'
    Internal:
      description: Storage failure.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/Error'
  schemas:
    Error:
      type: object
      required: [error, message]
      properties:
        error:
          type: string
          description: 'Machine-readable code: not_found, invalid_query, payload_too_large, internal, ...'
        message:
          type: string
        field:
          type: string
        limit_bytes:
          type: integer
    InvalidCaseError:
      type: object
      required: [error, field, rule, message]
      properties:
        error:
          const: invalid_case
        field:
          type: string
          description: Dotted path of the offending field, e.g. `design.cone_half_angle_deg`, or `(case)`.
        rule:
          type: string
        message:
          type: string
    StatusError:
      type: object
      required: [error, status, message]
      properties:
        error:
          type: string
          enum: [no_result, already_finished]
        status:
          $ref: '#/components/schemas/JobStatus'
        message:
          type: string
    JobStatus:
      type: string
      enum: [queued, running, converged, stalled, infeasible, diverged, out_of_model, cancelled, failed]
    Links:
      type: object
      required: [self, events, result, iterations, cancel, trajectory]
      properties:
        self: {type: string}
        events: {type: string}
        result: {type: string}
        iterations: {type: string}
        cancel: {type: string}
        trajectory: {type: string}
    JobCreated:
      type: object
      required: [id, status, links]
      properties:
        id:
          type: string
          format: uuid
        status:
          const: queued
        links:
          $ref: '#/components/schemas/Links'
    Progress:
      type: object
      required: [iteration, cost, psi_norm, gamma]
      properties:
        iteration: {type: integer}
        cost: {type: [number, 'null']}
        psi_norm: {type: [number, 'null']}
        gamma: {type: [number, 'null']}
    JobSummary:
      type: object
      required: [id, name, problem, status, created_at, started_at, finished_at, progress, mass_kg, max_q_pa]
      properties:
        id:
          type: string
          format: uuid
        name:
          type: string
        problem:
          type: string
          enum: [glide, glide_parachute]
        status:
          $ref: '#/components/schemas/JobStatus'
        created_at:
          type: string
          format: date-time
        started_at:
          type: [string, 'null']
          format: date-time
          description: Start of the latest attempt.
        finished_at:
          type: [string, 'null']
          format: date-time
        progress:
          oneOf:
            - $ref: '#/components/schemas/Progress'
            - type: 'null'
        mass_kg:
          type: [number, 'null']
          description: Final total mass (kg).
        max_q_pa:
          type: [number, 'null']
          description: Final maximum dynamic pressure (Pa).
        study_id:
          type: [string, 'null']
          description: The study this job is a point of (issue 14), else null.
        study_index:
          type: [integer, 'null']
          description: Its point index in that study.
    JobList:
      type: object
      required: [jobs, total, limit, offset]
      properties:
        jobs:
          type: array
          items:
            $ref: '#/components/schemas/JobSummary'
        total:
          type: integer
          description: Jobs matching the filter.
        limit: {type: integer}
        offset: {type: integer}
    JobDetail:
      allOf:
        - $ref: '#/components/schemas/JobSummary'
        - type: object
          required: [case, result_summary, error, attempts, links]
          properties:
            case:
              $ref: '#/components/schemas/Case'
            result_summary:
              description: The result without its trajectory, or null.
              oneOf:
                - $ref: '#/components/schemas/ResultSummary'
                - type: 'null'
            error:
              type: [string, 'null']
              description: Why a `failed` job has no result (e.g. a solver panic).
            attempts:
              type: integer
              description: Times a worker started this job (more than 1 after a restart).
            links:
              $ref: '#/components/schemas/Links'
    Case:
      type: object
      description: A case (CASES.md). Unknown fields are refused.
      required: [problem, landing, entry]
      additionalProperties: false
      properties:
        name: {type: string}
        problem:
          type: string
          enum: [glide, glide_parachute]
        landing:
          $ref: '#/components/schemas/State'
        entry:
          $ref: '#/components/schemas/State'
        vehicle:
          type: object
          additionalProperties: false
          properties:
            volume_m3: {type: number}
            lander_mass_kg: {type: number}
            payload_mass_kg: {type: number}
            aeroshell_areal_mass_kg_m2: {type: number}
        design:
          type: object
          additionalProperties: false
          properties:
            cone_half_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
            parachute_diameter_m: {type: number, exclusiveMinimum: 0}
            switch_time_s: {type: number, exclusiveMaximum: 0}
            fixed:
              type: array
              items:
                type: string
                enum: [cone_half_angle_deg, parachute_diameter_m, switch_time_s]
        control:
          type: object
          additionalProperties: false
          required: [alpha_deg]
          properties:
            alpha_deg:
              type: array
              items:
                type: array
                prefixItems:
                  - {type: number, maximum: 0}
                  - {type: number, minimum: -90, maximum: 90}
                minItems: 2
                maxItems: 2
        wind:
          type: object
          additionalProperties: false
          properties:
            profile:
              type: string
              enum: [none, least_extreme, median_oscillatory, most_extreme]
            scale: {type: number, minimum: 0}
            direction:
              type: string
              enum: [head, tail]
        constraints:
          type: object
          additionalProperties: false
          properties:
            q_max_pa: {type: [number, 'null']}
            q_weight: {type: [number, 'null']}
            q_max_parachute_pa: {type: [number, 'null']}
            q_weight_parachute: {type: [number, 'null']}
            alpha_max_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
        solver:
          type: object
          additionalProperties: false
          properties:
            step_s: {type: [number, 'null'], minimum: 0.001, maximum: 1}
            max_iterations: {type: [integer, 'null'], minimum: 1}
            tolerance_x_m: {type: [number, 'null']}
            tolerance_y_m: {type: [number, 'null']}
            tolerance_vx_mps: {type: [number, 'null']}
            gamma_tolerance: {type: [number, 'null']}
            constraint_gain: {type: [number, 'null']}
            direction:
              type: [string, 'null']
              enum: [newton_cg, lbfgs, steepest_descent, null]
            stall_cost_kg: {type: [number, 'null']}
            stall_iterations: {type: [integer, 'null']}
            alpha_rate_weight:
              type: [number, 'null']
              minimum: 0
              description: Weight w (kg s/rad^2) of the alpha-rate regulariser w * integral (d alpha/dt)^2 dt added to the optimiser's objective (not to the reported cost). Default 1e-3 for glide_parachute, 0 for glide; 0 switches it off.
        warm_start:
          type: object
          additionalProperties: false
          required: [job_id]
          description: Start from that finished job's design and angle-of-attack history (wind-independent; the built-in guess with that design if it leaves the model). 422 on `warm_start.job_id` if the job does not exist or has no result.
          properties:
            job_id: {type: string}
    State:
      type: object
      additionalProperties: false
      required: [x_m, y_m, vx_mps, vy_mps]
      properties:
        x_m: {type: number}
        y_m: {type: number, minimum: 0, maximum: 100000}
        vx_mps: {type: number}
        vy_mps: {type: number}
    Design:
      type: object
      required: [cone_half_angle_deg, parachute_diameter_m, switch_time_s]
      properties:
        cone_half_angle_deg: {type: number}
        parachute_diameter_m: {type: [number, 'null']}
        switch_time_s: {type: [number, 'null']}
    ResultSummary:
      type: object
      description: The result without `trajectory`. Non-finite numbers are null.
      required: [status, stop_reason, iterations, design, mass_kg, cost, penalty, gamma, constraint_violation, max_q_pa, flight_time_s, solver]
      properties:
        status:
          $ref: '#/components/schemas/JobStatus'
        stop_reason: {type: string}
        iterations: {type: integer}
        design:
          $ref: '#/components/schemas/Design'
        mass_kg:
          type: object
          required: [total, aeroshell, parachute, lander_or_payload]
          properties:
            total: {type: [number, 'null']}
            aeroshell: {type: [number, 'null']}
            parachute: {type: [number, 'null']}
            lander_or_payload: {type: [number, 'null']}
        cost: {type: [number, 'null']}
        penalty: {type: [number, 'null']}
        gamma: {type: [number, 'null']}
        constraint_violation:
          type: object
          required: [x_m, y_m, vx_mps]
          properties:
            x_m: {type: [number, 'null']}
            y_m: {type: [number, 'null']}
            vx_mps: {type: [number, 'null']}
        max_q_pa: {type: [number, 'null']}
        flight_time_s: {type: [number, 'null']}
        solver:
          type: object
          required: [step_s, direction, max_iterations]
          properties:
            step_s: {type: number}
            direction: {type: string}
            max_iterations: {type: integer}
            alpha_rate_weight: {type: number, description: 'the alpha-rate regulariser weight used (kg s/rad^2; 0: none)'}
        active_bounds:
          type: object
          properties:
            design:
              type: array
              items: {type: string}
    SolveResult:
      allOf:
        - $ref: '#/components/schemas/ResultSummary'
        - type: object
          required: [trajectory]
          properties:
            trajectory:
              $ref: '#/components/schemas/Trajectory'
    Trajectory:
      type: object
      description: Every integration grid point from landing (t = 0) back to entry.
      required: [t_s, x_m, y_m, vx_mps, vy_mps, theta_deg, alpha_deg, gamma_deg, q_pa, mach, wind_mps, phase]
      properties:
        t_s: {$ref: '#/components/schemas/Series'}
        x_m: {$ref: '#/components/schemas/Series'}
        y_m: {$ref: '#/components/schemas/Series'}
        vx_mps: {$ref: '#/components/schemas/Series'}
        vy_mps: {$ref: '#/components/schemas/Series'}
        theta_deg: {$ref: '#/components/schemas/Series'}
        alpha_deg: {$ref: '#/components/schemas/Series'}
        gamma_deg: {$ref: '#/components/schemas/Series'}
        q_pa: {$ref: '#/components/schemas/Series'}
        mach: {$ref: '#/components/schemas/Series'}
        wind_mps: {$ref: '#/components/schemas/Series'}
        phase:
          type: array
          items:
            type: string
            enum: [glide, parachute]
    Series:
      type: array
      items: {type: [number, 'null']}
    ProgressEvent:
      type: object
      required: [iteration, cost, mass_kg, penalty, psi_norm, gamma, step_scale, design, max_q_pa, phase]
      properties:
        iteration: {type: integer}
        cost: {type: [number, 'null']}
        mass_kg: {type: [number, 'null']}
        penalty: {type: [number, 'null']}
        psi_norm:
          type: [number, 'null']
          description: Weighted root-sum-square of psi (each component over its tolerance).
        gamma: {type: [number, 'null']}
        step_scale: {type: [number, 'null']}
        design:
          $ref: '#/components/schemas/Design'
        max_q_pa: {type: [number, 'null']}
        phase:
          type: string
          enum: [constraint, cost]
    IterationPage:
      type: object
      required: [iterations, next_after]
      properties:
        iterations:
          type: array
          items:
            $ref: '#/components/schemas/ProgressEvent'
        next_after:
          type: [integer, 'null']
          description: '`after` of the next page when this page is full, else null.'
    InvalidStudyError:
      type: object
      required: [error, field, rule, message]
      properties:
        error:
          const: invalid_study
        field:
          type: string
          description: e.g. `sweep.parameters[0].path`, `sweep.parameters[1].values[3]`, `base_case.design.cone_half_angle_deg`, `sweep.step`.
        rule:
          type: string
        message:
          type: string
    StudyStatus:
      type: string
      enum: [queued, running, finished, cancelled]
    StudyRequest:
      type: object
      required: [base_case, sweep]
      properties:
        name:
          type: string
        base_case:
          $ref: '#/components/schemas/Case'
        sweep:
          oneOf:
            - $ref: '#/components/schemas/GridSweep'
            - $ref: '#/components/schemas/ThresholdSweep'
    GridSweep:
      type: object
      required: [kind, parameters]
      properties:
        kind:
          const: grid
        parameters:
          type: array
          minItems: 1
          description: The points are the cartesian product of the values, first parameter outermost (at most 1000).
          items:
            type: object
            required: [path, values]
            properties:
              path:
                type: string
                description: Dotted path to a numeric field of the case, e.g. `constraints.q_max_pa`, `wind.scale`.
              values:
                type: array
                minItems: 1
                items:
                  type: number
        warm_start:
          type: string
          enum: [none, chain]
          default: none
          description: '`none`: independent points, in parallel on the workers. `chain`: each point starts from the previous result (from the built-in guess if that did not end converged or stalled).'
    ThresholdSweep:
      type: object
      required: [kind, path, start, step, max]
      description: The largest value of `path` at which the solve succeeds (converged or stalled), by continuation with warm starts and step halving down to `min_step`.
      properties:
        kind:
          const: threshold
        path:
          type: string
        start:
          type: number
        step:
          type: number
          exclusiveMinimum: 0
        min_step:
          type: number
          description: Defaults to `step`.
        max:
          type: number
    StudyPoint:
      type: object
      required: [index, values, job_id, status, iterations, mass_kg, max_q_pa, design, wall_s]
      properties:
        index: {type: integer}
        values:
          type: object
          description: Swept path -> value.
          additionalProperties:
            type: number
        job_id:
          type: [string, 'null']
          description: The child job (null for a chained point not yet due).
        status:
          $ref: '#/components/schemas/JobStatus'
        iterations: {type: [integer, 'null']}
        mass_kg: {type: [number, 'null']}
        max_q_pa: {type: [number, 'null']}
        design:
          type: [object, 'null']
          properties:
            cone_half_angle_deg: {type: [number, 'null']}
            parachute_diameter_m: {type: [number, 'null']}
            switch_time_s: {type: [number, 'null']}
        wall_s: {type: [number, 'null']}
        start:
          type: string
          enum: [guess, warm]
          description: Threshold studies only.
    Threshold:
      type: [object, 'null']
      description: Threshold studies only; the outcome so far, final once `finished` is true.
      properties:
        path: {type: string}
        largest_succeeded: {type: [number, 'null']}
        largest_succeeded_index: {type: [integer, 'null']}
        largest_succeeded_job_id: {type: [string, 'null']}
        first_failed:
          type: [object, 'null']
          properties:
            value: {type: number}
            status: {type: string}
        finished: {type: boolean}
        reached_max: {type: boolean}
    StudySummary:
      type: object
      required: [id, name, owner, kind, status, created_at, finished_at, paths, total_points, counts, threshold, links]
      properties:
        id: {type: string, format: uuid}
        name: {type: string}
        owner:
          type: string
          description: '`local` until issue 13 (owners) lands.'
        kind:
          type: string
          enum: [grid, threshold]
        status:
          $ref: '#/components/schemas/StudyStatus'
        created_at: {type: string, format: date-time}
        finished_at: {type: [string, 'null'], format: date-time}
        paths:
          type: array
          items: {type: string}
        total_points: {type: integer}
        counts:
          type: object
          description: Points by status.
          additionalProperties: {type: integer}
        threshold:
          $ref: '#/components/schemas/Threshold'
        links:
          type: object
          properties:
            self: {type: string}
            results: {type: string}
            events: {type: string}
            cancel: {type: string}
            jobs: {type: string}
            dashboard: {type: string}
    StudyDetail:
      allOf:
        - $ref: '#/components/schemas/StudySummary'
        - type: object
          required: [sweep, base_case, points]
          properties:
            sweep:
              oneOf:
                - $ref: '#/components/schemas/GridSweep'
                - $ref: '#/components/schemas/ThresholdSweep'
            base_case:
              $ref: '#/components/schemas/Case'
            points:
              type: array
              items:
                $ref: '#/components/schemas/StudyPoint'
      required: [id, name, owner, kind, status, created_at, finished_at, counts, points, threshold, sweep]
    StudyList:
      type: object
      required: [studies, total, limit, offset]
      properties:
        studies:
          type: array
          items:
            $ref: '#/components/schemas/StudySummary'
        total: {type: integer}
        limit: {type: integer}
        offset: {type: integer}
    StudyResults:
      type: object
      required: [id, status, paths, points, threshold]
      properties:
        id: {type: string}
        status:
          $ref: '#/components/schemas/StudyStatus'
        paths:
          type: array
          items: {type: string}
        points:
          type: array
          items:
            $ref: '#/components/schemas/StudyPoint'
        threshold:
          $ref: '#/components/schemas/Threshold'
