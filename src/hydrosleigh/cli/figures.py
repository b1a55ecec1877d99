"""``hydrosleigh figures [--out DIR] [--format png|svg|pdf]``: the reference paper's figures."""

from __future__ import annotations

from ..io.atomic import check_output_directory

__all__ = ["register", "run"]


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "figures", help="draw the reference paper's figures (Figs. 1-3) and a captions file",
        description="Draw Figs. 1a-b, 2a-b and 3a-c of the reference paper into DIR, with captions.txt "
                    "stating the parameters. Only those files are written (atomically).",
    )
    parser.add_argument("--out", default="figures", metavar="DIR", help="output directory (default: ./figures)")
    parser.add_argument("--format", choices=("png", "svg", "pdf"), default="png", help="file format (default png)")
    parser.add_argument("--circulation", action="store_true",
                        help="also the figures of the sleigh with circulation: the phase portrait with the shifted "
                             "line of equilibria and the critical orbit; rosette, drift and asymptotic paths")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..plots import write_paper_figures

    out = check_output_directory(args.out, "--out")
    out.mkdir(parents=True, exist_ok=True)
    figures = write_paper_figures(out, args.format)
    if args.circulation:
        from ..plots.circulation import write_circulation_figures

        figures = [*figures, *write_circulation_figures(out, args.format)]
    print(f"hydrosleigh figures: wrote {len(figures)} figures and captions.txt to {out}")
    for figure in figures:
        print(f"  {figure.name}")
    return 0
