"""kinlab.hierarchy: transform trees in 2-D and 3-D."""

import numpy as np
import pytest

from kinlab.hierarchy import Node, chain
from kinlab.transforms import homogeneous, rotation_2d, rotation_x, rotation_z, translation


def planar_chain():
    """Two unit links, angles a and b: the classic planar two-link chain."""
    tip = Node("tip", geometry=[[1.0, 0.0]])
    link2 = Node("link2", local=lambda k: homogeneous(rotation_2d(k["b"])), children=[tip])
    mid = Node("mid", local=translation([1.0, 0.0]), children=[link2])
    return Node("base", local=lambda k: homogeneous(rotation_2d(k["a"])), children=[mid])


def test_world_is_product_along_the_path():
    root = planar_chain()
    W = root.world_transforms({"a": 0.3, "b": -1.2})
    expected = homogeneous(rotation_2d(0.3)) @ translation([1.0, 0.0]) @ homogeneous(rotation_2d(-1.2))
    np.testing.assert_allclose(W["link2"], expected)
    np.testing.assert_allclose(W["tip"], expected)            # identity local: same as parent
    np.testing.assert_allclose(root.world_matrix("tip", {"a": 0.3, "b": -1.2}), expected)


def test_world_matrix_of_an_identity_path_agrees_with_world_transforms():
    # "pivot" has no transform and no geometry: its world matrix is the identity of the tree's
    # dimension (3 x 3 here, from the sibling branch), in both methods
    root = Node("root", children=[Node("pivot"), Node("arm", local=translation([2.0, 0.0]))])
    np.testing.assert_array_equal(root.world_matrix("pivot"), np.eye(3))
    np.testing.assert_array_equal(root.world_matrix("pivot"), root.world_transforms()["pivot"])
    with pytest.raises(ValueError, match="cannot tell 2-D from 3-D"):
        Node("alone", children=[Node("empty")]).world_matrix("empty")


def test_world_geometry_two_link_closed_form():
    root = planar_chain()
    a, b = 0.4, 0.9
    tip = root.world_geometry({"a": a, "b": b})["tip"]
    np.testing.assert_allclose(tip[0], [np.cos(a) + np.cos(a + b), np.sin(a) + np.sin(a + b)], atol=1e-12)


def test_knob_stacks_give_stacks_in_one_traversal():
    root = planar_chain()
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-3, 3, (2, 200))
    W = root.world_transforms({"a": a, "b": b})
    assert W["tip"].shape == (200, 3, 3)
    assert W["mid"].shape == (200, 3, 3)
    G = root.world_geometry({"a": a, "b": b})["tip"]
    assert G.shape == (200, 1, 2)
    np.testing.assert_allclose(G[:, 0, 0], np.cos(a) + np.cos(a + b), atol=1e-12)
    # the stacked result equals the per-pose results
    for i in (0, 57, 199):
        np.testing.assert_allclose(root.world_transforms({"a": a[i], "b": b[i]})["tip"], W["tip"][i], atol=1e-12)


def test_three_d_tree():
    leaf = Node("leaf", geometry=[[0.0, 1.0, 0.0]])
    mid = Node("mid", local=lambda k: homogeneous(rotation_x(k["x"])), children=[leaf])
    root = Node("root", local=homogeneous(rotation_z(np.pi / 2), [1.0, 2.0, 3.0]), children=[mid])
    P = root.world_geometry({"x": np.pi / 2})["leaf"][0]
    # R_x(90°) takes y to z; R_z(90°) leaves z; then translate
    np.testing.assert_allclose(P, [1.0, 2.0, 4.0], atol=1e-12)
    assert root.world_transforms({"x": 0.0})["leaf"].shape == (4, 4)


def test_grouping_nodes_and_siblings():
    a = Node("a", geometry=[[1.0, 0.0]])
    b = Node("b", local=translation([0.0, 2.0]), geometry=[[1.0, 0.0]])
    root = Node("group", children=[a, b])       # no local: identity
    G = root.world_geometry()
    np.testing.assert_allclose(G["a"], [[1.0, 0.0]])
    np.testing.assert_allclose(G["b"], [[1.0, 2.0]])
    np.testing.assert_allclose(root.world_transforms()["group"], np.eye(3))


def test_transformation_applies_to_everything_under_it():
    a = Node("a", geometry=[[1.0, 0.0]])
    b = Node("b", geometry=[[0.0, 1.0]])
    root = Node("move", local=translation([5.0, 0.0]), children=[Node("g", children=[a, b])])
    G = root.world_geometry()
    np.testing.assert_allclose(G["a"], [[6.0, 0.0]])
    np.testing.assert_allclose(G["b"], [[5.0, 1.0]])


def test_walk_is_preorder_and_parents_first():
    root = planar_chain()
    order = [n.name for n, _ in root.walk()]
    assert order == ["base", "mid", "link2", "tip"]
    parents = {n.name: (p.name if p else None) for n, p in root.walk()}
    assert parents == {"base": None, "mid": "base", "link2": "mid", "tip": "link2"}


def test_kinds_and_render():
    root = planar_chain()
    assert root.find("tip").kind == "primitive"
    assert root.kind == "transform"
    assert root.render().splitlines() == ["base", "└── mid", "    └── link2", "        └── tip [primitive]"]


def test_path_to_and_chain():
    root = planar_chain()
    assert [n.name for n in root.path_to("tip")] == ["base", "mid", "link2", "tip"]
    M = chain(root.path_to("link2"), {"a": 0.0, "b": 0.0})
    np.testing.assert_allclose(M, translation([1.0, 0.0]))


def test_missing_knob_names_the_node():
    root = planar_chain()
    with pytest.raises(KeyError, match="node 'link2' needs the knob 'b'"):
        root.world_transforms({"a": 0.1})


def test_duplicate_names_rejected():
    root = Node("x", local=np.eye(3), children=[Node("x", geometry=[[0.0, 0.0]])])
    with pytest.raises(ValueError, match="used by two nodes"):
        root.world_transforms()


def test_unknown_name():
    with pytest.raises(KeyError, match="no node named 'nope'"):
        planar_chain().find("nope")


def test_bad_inputs():
    with pytest.raises(ValueError, match="homogeneous"):
        Node("bad", local=np.eye(2))
    with pytest.raises(ValueError, match="geometry"):
        Node("bad", geometry=[1.0, 2.0])
    with pytest.raises(TypeError):
        Node("ok").add("not a node")
    with pytest.raises(ValueError, match="non-empty"):
        Node("")


def test_mixed_dimensions_rejected():
    root = Node("r", local=np.eye(3), children=[Node("c", local=np.eye(4))])
    with pytest.raises(ValueError, match="4x4 transform in a tree of 3x3"):
        root.world_transforms()


def test_no_transform_no_geometry():
    with pytest.raises(ValueError, match="cannot tell"):
        Node("empty").world_transforms()


def test_draw_uses_transform_and_primitive_boxes():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from kinlab.plotting.trees import NODE_STYLES, draw_hierarchy

    fig, ax = plt.subplots()
    pos = draw_hierarchy(ax, planar_chain(), labels={"tip": "TIP"})
    assert set(pos) == {"base", "mid", "link2", "tip"}
    assert pos["base"][1] > pos["tip"][1]          # root on top
    texts = {t.get_text(): t for t in ax.texts}
    assert "TIP" in texts and "base" in texts
    assert texts["TIP"].get_bbox_patch().get_facecolor()[:3] == pytest.approx(
        matplotlib.colors.to_rgb(NODE_STYLES["primitive"]["fc"]))
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["transformation (inner node)",
                                                                   "geometric primitive (leaf)"]
    plt.close(fig)
