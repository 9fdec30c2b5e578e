"""Sphinx configuration of the nh_sim docs (``./dev docs``: doc/_build/html).

The layout is rosdoc2's (doc/conf.py, doc/index.md), its theme (sphinx_rtd_theme); Markdown
pages by myst-parser. The math is rendered by the MathJax that sphinx-mathjax-offline ships
(copied into _static/mathjax: the site needs no network), as SVG (no web fonts to load).
The parameter, topic and equation tables are generated at build time by the local
extension doc/_ext/nh_sim_docs.py from the code itself (it builds every executable's
node without spinning it: ROS 2 discovery is kept on this host).
"""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE / '_ext'), str(HERE.parent)]
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'  # the network rule
os.environ.pop('ROS_STATIC_PEERS', None)

project = 'nh_sim'
author = 'nh_sim developers'
copyright = '2026, nh_sim developers'
release = version = '0.1.0'

extensions = ['myst_parser', 'sphinx.ext.autodoc', 'sphinx.ext.napoleon',
              'sphinx.ext.mathjax', 'sphinx-mathjax-offline', 'sphinx_rtd_theme', 'nh_sim_docs']
myst_enable_extensions = ['dollarmath', 'colon_fence', 'deflist']
myst_heading_anchors = 3
source_suffix = {'.md': 'markdown'}
exclude_patterns = ['_build', '_ext', 'README.md']
autodoc_member_order = 'bysource'
autodoc_default_options = {'members': True, 'show-inheritance': False}
autodoc_typehints = 'description'
suppress_warnings = ['myst.header']
html_theme = 'sphinx_rtd_theme'
html_static_path = ['_static']
html_css_files = ['nh_sim.css']  # wide tables scroll inside the page, cells wrap
html_title = 'nh_sim'
nitpicky = False


def setup(app):
    """MathJax's SVG output (after sphinx-mathjax-offline chose its CommonHTML one)."""
    app.config.mathjax_path = 'mathjax/tex-svg.js'
