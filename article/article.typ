// The reproduction as a ReScience C article. Every number, verdict and quotation comes
// from the data file that dascs_repro.pipeline.article_data writes from the pipeline's
// outputs (rule `article`, docs/article.md): none is typed here.
#let d = json(sys.inputs.data)

#set document(title: d.title, author: d.authors, date: none)
#set page(paper: "a4", margin: (x: 1.9cm, top: 2.2cm, bottom: 2cm), numbering: "1",
  header: context if counter(page).get().first() > 1 [
    #set text(size: 7.5pt, fill: luma(90))
    ReScience C · #d.title #h(1fr) #d.authors.join(", ")
  ])
#set text(size: 9.5pt, lang: "en")
#set par(justify: true)
#set heading(numbering: "1.", supplement: [Section])
#show heading: set block(above: 1.3em, below: 0.7em)
#show figure.caption: set text(size: 8.5pt)
#set table(stroke: 0.4pt + luma(160), inset: 3.5pt)
#show table: set text(size: 7.8pt)
#show table: set par(justify: false)

#let verdict-colour(v) = if v == "holds here" or v == "better" { rgb("#1a7f37") } else if v == "cannot be tested" or v == "untested" or v == "on a par" { rgb("#7a6a00") } else { rgb("#b42318") }
#let verdict(v) = text(fill: verdict-colour(v), weight: "bold", v)

// --- title block ---------------------------------------------------------------------
#block(fill: luma(240), inset: 8pt, width: 100%)[
  #text(size: 8pt, tracking: 0.5pt)[RESCIENCE C · REPLICATION · #upper(d.keywords)]
]
#v(4pt)
#text(size: 17pt, weight: "bold")[#d.title]
#v(2pt)
#text(size: 10.5pt)[#d.authors.join(", ")]

#grid(columns: (1fr, 1fr), gutter: 10pt,
  [*A replication of* #d.original.cite \ DOI: #link(d.original.url)[#d.original.doi]],
  [*Code* #d.code \ *Title's verdict* #if d.prefix == "" [none: no claim of the paper could be tested in scenario #raw(d.scenario)] else [#d.prefix: #d.tally.holds of #d.tally.testable testable claims hold in scenario #raw(d.scenario)].])

*Abstract.* #d.abstract

#block(inset: (left: 8pt), stroke: (left: 2pt + luma(180)))[
  #set text(size: 8.5pt)
  *Rule of the title.* #d.title_rule
]

#if not d.compared_with_paper [
  #block(fill: rgb("#fff4e5"), inset: 6pt, width: 100%)[
    *This run's scenario #raw(d.scenario) is not the paper's experiment* (its
    `compare_with_paper` is false): its Table 2 has no paper column, and its numbers
    are not comparable with the paper's.
  ]
]

= The original and its claims
The original simulates a Stewart platform tracking a circle, with a payload landing
suddenly during the motion, and compares the DASCS with Seraji's SMRAC. The audit reads each of its claims
as below; "on the paper's own Table 2" says whether the paper's numbers support it.

#table(columns: (auto, 1fr, auto),
  table.header([*claim*], [*statement* (where)], [*on the paper's own Table 2*]),
  ..d.claims.map(c => ([#raw(c.id)], [#c.statement #text(fill: luma(100))[(#c.location)]], [#c.paper_verdict])).flatten())

= What was reproduced and how <method>
The plant is an Exudyn multibody model of the manipulator; both controllers run the
paper's control law with its adaptation laws, the SMRAC with $r = q_e$ and $u = q_d$
(the DASCS without synchronization)#if d.conditions != none and d.conditions.leakage != "" [,
*plus a leakage on the adapted gains that the paper does not have* (rates
#d.conditions.leakage, 1/s, in the shared gains below): without it the adapted gains
multiplying the errors drift under sensor noise until the loop fails; it also keeps the
errors from shrinking to zero after the payload, so the settling verdicts below turn on
this choice as much as on the paper's laws].
#if d.conditions == none [
  The audit tested no claim on scenario #raw(d.scenario) in this run, so its conditions
  are not recorded here (see the run's config).

] else [
  The values the paper states, beside ours in scenario #raw(d.scenario):
  
  #table(columns: (auto, auto, auto, auto),
    table.header([*key*], [*the paper*], [*ours*], [*same*]),
    ..d.conditions.setup.map(s => ([#raw(s.key)], [#s.paper], [#s.ours], [#s.same])).flatten())
  
  The scenario's settings (as the audit records them with every verdict):
  
  #table(columns: (auto, 1fr),
    table.header([*setting*], [*value*]),
    ..d.conditions.settings.map(c => ([#raw(c.key)], [#c.value])).flatten())
  
  The controllers, each with its own constants and the gains it shares:
  
  #table(columns: (auto, auto, auto, 1fr),
    table.header([*controller*], [*type*], [*own constants*], [*shared gains*]),
    ..d.conditions.controllers.map(c => ([#c.name], [#c.type], [#c.own], [#c.common])).flatten())
]

*Every value the paper leaves open* (the audit's findings of kind `unstated_parameter`)
and the choice this reproduction made:

#table(columns: (auto, auto, 1fr, 1fr),
  table.header([*finding*], [*severity*], [*what the paper omits*], [*our choice*]),
  ..d.audit.unstated.map(u => ([#raw(u.id)], [#u.severity], [#u.missing], [#u.choice])).flatten())

= Table 2 side by side
Table 2 of scenario #raw(d.scenario): the paper's value as printed, ours, and ours / paper,
in the unit of each row (#d.eps_unit_note).

#let t2 = d.table2
#let head = t2.statistics.map(s => t2.controllers.map(c => table.cell(colspan: 3, align: center)[*#c #s*])).flatten()
#table(columns: 2 + 3 * t2.controllers.len() * t2.statistics.len(), align: right,
  table.header(table.cell(rowspan: 2)[*row*], table.cell(rowspan: 2)[*unit*], ..head,
    ..range(t2.controllers.len() * t2.statistics.len()).map(_ => ([paper], [ours], [ratio])).flatten()),
  ..t2.rows.map(r => ([#r.quantity], [#r.unit], ..r.cells.map(c => ([#c.paper], [#c.ours], [#c.ratio])).flatten())).flatten())

= The figures beside the paper's descriptions
Each of the paper's Figures 8–14 beside ours of scenario #raw(d.scenario): the paper's
caption, then every sentence of its text about the figure (quoted), the quantities the
sentence names against the one our figure plots, and the behaviour it states as our run
shows it (the audit's figure descriptions; a verdict speaks of this run, @verdicts).

#for f in d.figures [
  #block(breakable: false)[
    #grid(columns: (1.05fr, 1fr), gutter: 10pt, align: top,
      if f.path == none [_Our figure is not in this build._] else [
        #figure(image(f.path, width: 100%), numbering: none,
          caption: [Ours: the paper's Figure #f.number in scenario #raw(d.scenario), plotting the #f.plots.])],
      [
        *The paper's Figure #f.number:* "#f.caption"
        #v(2pt)
        #set text(size: 7.8pt)
        #for st in f.statements [
          #block(inset: (left: 5pt), stroke: (left: 1.5pt + luma(190)), above: 5pt, below: 3pt)[
            #text(style: "italic")["#st.quote"] \
            _Quantity:_ #st.quantity.
            #if st.verdict != "–" [ _In our run:_ #verdict(st.verdict) #if st.test == "none" [(#st.detail).] else [(#st.test). #st.detail]]
          ]
        ]
      ])
  ]
]

#if d.animation != none [
  #let a = d.animation
  #figure(image(a.path, width: 100%), numbering: none, caption: [A frame of the animation
    (GIF, in the workflow's report) at t = #a.time s, the payload just landed:
    #a.controllers.join(" and ") side by side, seen from above and from the side. The
    tracking error is drawn #a.magnification times larger (the platform at
    X#sub[d] + #a.magnification (X − X#sub[d])); black dashed: the desired path and the
    platform at the desired pose; grey square: the payload.])
]

= The audit's major findings
The audit finds #d.audit.total inconsistencies of the paper, #d.audit.by_severity.major major and
#d.audit.by_severity.minor minor, and #d.audit.passed_checks checks it passes. By kind:

#table(columns: 3, table.header([*kind*], [*major*], [*minor*]),
  ..d.audit.by_kind.map(k => ([#k.kind], [#k.major], [#k.minor])).flatten())

The major ones:

#table(columns: (auto, auto, 1fr), table.header([*finding*], [*kind*], [*what*]),
  ..d.audit.major.map(m => ([#raw(m.id)], [#m.kind], [#m.detail])).flatten())

= Each claim's verdict in our runs <verdicts>
A verdict speaks of this reproduction, not of the paper: it is measured under the
conditions of its scenario (@method for #raw(d.scenario)) and, for a settling claim,
under each settling rule. Ratios are SMRAC / DASCS per row where the claim reads one.
Each verdict's evidence row by row is in Part 2 of the audit's report
(#raw("results/audit/paper_audit.md")).
#if d.scenarios.len() > 0 [
  The other scenarios, as they differ from #raw(d.scenario) (their values are in the
  config; the README says what each is for and how far its verdicts reach):

  #table(columns: (auto, 1fr),
    table.header([*scenario*], [*differs from #raw(d.scenario) in*]),
    ..d.scenarios.map(s => ([#raw(s.name)], [#s.differs])).flatten())
]

#if d.claims.all(c => c.verdicts.len() == 0) [
  No claim was tested in this run (no scenario reproduces the paper's experiment).
]
#for c in d.claims.filter(c => c.verdicts.len() > 0) [
  *#c.id*: #c.statement
  #table(columns: (auto, auto, auto, 1fr),
    table.header([*scenario*], [*settling rule*], [*verdict*], [*what the runs show*]),
    ..c.verdicts.map(v => ([#raw(v.scenario)], [#v.rule], verdict(v.verdict),
      [#v.brief#if v.ratios.len() > 0 [: #v.ratios.join(", ")]])).flatten())
]

= The fair comparison#if d.comparison != none and d.comparison.caveat != "" [ (provisional)]
#if d.comparison == none [
  No committed comparison run: no verdict.
] else [
  Besides the paper's two controllers, the fixed-gain baselines an engineer would build
  first (neither is in the paper): *PID*, a decentralized PID on each leg's error, and
  *PID_FF*, the same PID plus a feedforward of the plant's inverse dynamics along the
  desired motion, without the payload; unless the family is configured with a model error
  (`model_error`), that model is the simulated plant's own, an oracle no engineer has, so
  PID_FF bounds what a model-based baseline reaches. #d.comparison.conditions (Source:
  #d.comparison.source.) #d.comparison.caveat

  #for p in d.comparison.pairs [
    *#p.name* (ratio: the other's / the first's; above 1 the first is better)
    #table(columns: 2 + p.measures.len(),
      table.header([*gain margin ≥*], [*#d.comparison.margin margin ≥ (ms)*], ..p.measures.map(m => [*#m*])),
      ..p.rows.map(r => ([#r.gain_margin], [#r.delay_margin_ms],
        ..r.cells.map(c => if c == none [–] else [#verdict(c.verdict) ×#c.ratio: #c.first against #c.other]))).flatten())
  ]
]

#block(breakable: false)[
= The calibration
The calibration searches the values the paper leaves open against Table 2; its records
are committed. R is the #d.calibrations.first().objective.

#table(columns: (1fr, auto, auto, auto, auto),
  table.header([*record*], [*R*], [*within the goal*], [*evaluations*], [*seed*]),
  ..d.calibrations.map(c => ([#raw(c.path)], [#c.residual], [#c.within_goal of #c.values (mean within ×#c.goal.mean, max within ×#c.goal.max)], [#c.evaluations], [#c.seed],
    table.cell(colspan: 5)[_budget:_ #c.budget\; _best point:_ #c.best.map(b => [#b.key #b.value]).join(", ")])).flatten())

Records of the same search from different seeds that end at different best points say
that Table 2 does not pin those values down.
]

= What could not be reproduced, and why
The claims that do not hold in scenario #raw(d.scenario), with their verdicts (the evidence
is in @verdicts):

#if d.not_reproduced.claims.len() == 0 [
  None tested here fails (#d.tally.holds of #d.tally.testable testable claims hold).
]
#for c in d.not_reproduced.claims [
  - #raw(c.id): #c.statement (#c.why)
]

What the paper's transcription cannot check (it has the captions but no image):

#for u in d.not_reproduced.unchecked [
  - "#u.quote": #u.why
]

// The works the article leans on; the original's reference is the data file's (metadata.yaml).
= References
#set text(size: 8.5pt)
+ The original: #d.original.cite DOI: #link(d.original.url)[#d.original.doi].
+ H. Seraji, "Decentralized adaptive control of manipulators: theory, simulation, and
  experimentation", _IEEE Transactions on Robotics and Automation_ 5(2), 183–201 (1989):
  the SMRAC, the original's reference [30].
+ J.-J. E. Slotine and W. Li, _Applied Nonlinear Control_, Prentice Hall (1991): Barbalat's
  lemma as the audit states it.
+ J. Gerstmayr, "Exudyn – a C++-based Python package for flexible multibody systems",
  _Multibody System Dynamics_ (2023): the multibody solver of the plant.
+ F. Mölder et al., "Sustainable data analysis with Snakemake", _F1000Research_ 10, 33
  (2021): the pipeline.
+ S. Fuller et al., "The Python Control Systems Library (python-control)", _60th IEEE
  Conference on Decision and Control_ (2021): the frequency-domain margins.
