/*  The world model of TSKMSTR: the AL-like affixment graph of thesis
    5.6.1, in the modules that make it up.  Load this one to have all of
    it; each part can be loaded alone.
*/
:- module(world, []).
:- reexport(world_graph,
            [ world_node/2,
              world_arc/2,
              world_arcs/2,
              world_arcs_key/4,
              world_arc_between/4,
              world_part_arcs/3,
              world_update_arcs/4,
              world_path/4,
              world_locate/4,
              world_locations/4,
              world_location/3,
              steps_ht/2,
              node_words/2
            ]).
:- reexport(world_state).
:- reexport(world_build,
            [ cell_world/2,
              cell_scene_world/2,
              world_assign/4
            ]).
:- reexport(world_tool).
:- reexport(world_sighting).

/** <module> The world model (thesis 5.6.1)

The world model is a value, world(Arcs, Index, Data): every operation
makes a new world and leaves the old one intact, so a snapshot is just
the old value.  Its parts (doc/world.md, "The world model"):

    world_graph.pl      the arc graph: arcs, the index, the breadth-first
                        search, paths and locations
    world_state.pl      what the world knows beside its arcs: robot,
                        object library, cameras, table, joints, parts
    world_build.pl      the world of a cell, and assigned labels
    world_tool.pl       the tool assembly, isolate_tool, affix and unfix
    world_sighting.pl   a part the vision station reported, placed through
                        its camera's geometry

world_vision.pl, beside them, consults the vision station and uses
world_sighting.pl for what it reports; taskeq.pl (the task equations)
and safety.pl are built on this module.

This module re-exports the public predicates of those five; the ones
they share among themselves only (world_graph's data and reach
predicates, world_build's arc makers) are not re-exported.
*/
