"""sphinx-gallery image scraper for hydrosleigh's figures, which never go through pyplot: every
:class:`matplotlib.figure.Figure` in the example's globals that has not been shown yet is saved."""

from __future__ import annotations


def scrape(block, block_vars, gallery_conf):
    from matplotlib.figure import Figure
    from sphinx_gallery.scrapers import figure_rst

    done = block_vars.setdefault("hydrosleigh_scraped", set())
    paths = []
    for value in list(block_vars["example_globals"].values()):
        if isinstance(value, Figure) and id(value) not in done:
            done.add(id(value))
            path = next(block_vars["image_path_iterator"])
            value.savefig(path, dpi=90)
            paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])


def _get_sg_image_scraper():
    return scrape
