#!/usr/bin/env python3
"""No throw on the audio path: every `throw` in the code the audio callback runs through
(engine/, synth/, instruments/, host/) must sit in a function that runs only off the
audio thread (loading, resolving, building, opening devices). Those functions are listed below,
reviewed one by one; a throw anywhere else fails this check, so a new one must be looked at.

The audio thread enters through AudioEngine::Process, ScenePlayer::Process and
ScenePlayer::Apply; what they reach is marked noexcept where it matters (ApplyMsdOp, the
Try* structure calls, Physics::Apply and Reset).

Usage: audio_path_throws.py SOURCE_DIR [--list]"""
import os
import re
import sys

# (file, enclosing function): reviewed, control thread or load time only.
CONTROL_PATH = {
    ("engine/force_table.cpp", "ForceTable::Load"),
    ("engine/force_table.cpp", "ForceTable::FromPoints"),
    ("engine/model.cpp", "Model<S>::Model"),
    ("engine/wide_model.cpp", "WideModel<S>::WideModel"),  # built at load (Polyphony)
    ("engine/model.cpp", "Model<S>::SetIntegrator"),
    ("engine/model.cpp", "Model<S>::CheckMass"),  # AddMass's checks; and the scene loader's
    ("engine/model.cpp", "Model<S>::AddLink"),
    ("engine/model.cpp", "Model<S>::SetLinkKind"),
    ("engine/model.cpp", "Model<S>::AddProxy"),  # structural, at load (BuildSceneModel)
    # The flock's setup: structural, at load (BuildSceneModel); the tick's relink is noexcept.
    ("engine/flock.cpp", "Model<S>::SetFlock"),
    ("engine/msd_message.cpp", "Fail"),
    ("engine/msd_program.cpp", "Fail"),
    ("instruments/scene/msd_script.cpp", "Fail"),
    # The editor (app/gui/editor.cpp, control thread): refused edits and saves.
    ("instruments/edit/model_editor.cpp", "Refuse"),
    ("instruments/scene/presets.cpp", "EmptyScene"),
    ("instruments/scene/scene_writer.cpp", "MsdScriptText"),
    ("instruments/scene/scene_writer.cpp", "ReadFile"),
    ("instruments/scene/scene_writer.cpp", "SaveEditedScene"),
    ("instruments/scene/scene_writer.cpp", "TomlSceneText"),
    ("instruments/scene/scene_writer.cpp", "TomlText"),  # a save (control thread): a proxy refused
    ("instruments/scene/scene_writer.cpp", "TableFile"),
    ("instruments/scene/scene_writer.cpp", "WriteWhole"),
    # A save's references renumbered (control thread, SaveEditedScene).
    ("instruments/scene/saved_numbers.cpp", "SavedNumbers::Mass"),
    ("instruments/scene/saved_numbers.cpp", "SavedNumbers::Link"),
    ("instruments/scene/saved_numbers.cpp", "SavedNumbers::TomlReferences"),
    # A save's layout (which elements a binding makes) and its file names (SaveEditedScene).
    ("instruments/scene/saved_layout.cpp", "Refuse"),
    ("instruments/scene/saved_layout.cpp", "LayOutSavedScene"),
    ("instruments/scene/scene_writer.cpp", "FilesFrom"),
    ("instruments/scene/msd_script.cpp", "LoadMsdScript"),
    ("instruments/scene/presets.cpp", "LoadScene"),
    # The LV2 plugin: instantiate and the worker's scene build (run() only swaps pointers).
    ("lv2/instrument.cpp", "Instrument::Instrument"),
    ("lv2/instrument_worker.cpp", "Instrument::Build"),
    # Delaunay meshes are made at load (instruments/scene/delaunay.h); the script's parser names the
    # function of Triangulate3's bound on cells after the CGAL call that opens it.
    ("instruments/scene/delaunay_cgal.cpp", "Coincide"),
    ("instruments/scene/delaunay_cgal.cpp", "CGAL::spatial_sort"),
    ("instruments/scene/delaunay_cgal.cpp", "TriangulateDelaunay"),
    ("instruments/scene/scene_load_context.h", "ForEachTable"),
    ("instruments/scene/scene_loader.cpp", "CheckPolyphony"),
    ("instruments/scene/scene_load_context.cpp", "LoadContext::Sub"),
    ("instruments/scene/scene_loader.cpp", "ReadModel"),
    ("instruments/scene/scene_structure.cpp", "ReadScript"),
    ("instruments/scene/scene_structure.cpp", "ReadMdl"),  # [model] mdl: at load
    ("instruments/scene/mdl_scene.cpp", "SceneFromMdlText"),  # a .mdl at load
    ("instruments/scene/mdl_scene.cpp", "SceneFromMdlFile"),
    ("instruments/scene/mdl_writer.cpp", "Refuse"),  # msdsynth export
    ("instruments/scene/scene_writer.cpp", "ScriptText"),  # the editor's save: a signed link refused
    ("instruments/scene/scene_loader.cpp", "LoadSceneFile"),
    ("instruments/scene/scene_loader.cpp", "LoadSceneText"),
    ("instruments/play/scene_player.cpp", "ScenePlayer::PrepareEdit"),
    ("instruments/play/scene_player.cpp", "ScenePlayer::PrepareMessage"),  # control: a refusal
    ("instruments/play/scene_player.cpp", "ScenePlayer::ResolveAnswers"),  # control: a poly refusal
    ("instruments/scene/scene_writer.cpp", "CheckSaveTarget"),  # the editor's save, before writing
    ("host/terminal_command.cpp", "Help"),  # the terminal's `help`, parsed on its thread
    ("instruments/play/edit_mailbox.cpp", "EditMailbox::Prepare"),
    ("instruments/play/edit_mailbox.cpp", "EditMailbox::ResolveAnswers"),  # control thread: OSC get
    ("instruments/scene/toml_fields.cpp", "TomlFields::Fail"),
    ("instruments/scene/toml_fields.cpp", "SyntaxError"),
    ("instruments/scene/toml_fields.cpp", "ParseTomlFile"),
    ("host/audio_engine.cpp", "AudioEngine::AudioEngine"),
    ("host/audio_engine.cpp", "AudioEngine::AddMidiSource"),
    ("host/audio_stream.cpp", "AudioStream::AudioStream"),
    ("host/audio_stream.cpp", "AudioStream::Start"),
    ("host/audio_stream.cpp", "ApiByName"),
    # JACK's own client for more than two channels: opened and started on the control thread.
    ("host/jack_stream.cpp", "JackStream::JackStream"),
    ("host/jack_stream.cpp", "JackStream::Start"),
    ("host/midi_input.cpp", "MidiApiByName"),
    ("host/midi_input.cpp", "ListMidiInputs"),
    ("host/midi_input.cpp", "MidiInputs::MidiInputs"),
    ("host/recorder.cpp", "Recorder::Stop"),
    ("host/osc_request.cpp", "Refuse"),
    ("host/osc_receiver.cpp", "OscReceiver::OscReceiver"),
    # A live session's refusals, before or as it starts (issue 25): --tick external on an
    # audio-rate scene, a device rate outside the voices' range, a window that cannot open.
    ("host/live_session.cpp", "SessionScene"),
    ("host/live_session.cpp", "LiveSession::Impl::Impl"),
    ("host/live_doors.cpp", "WindowDoor::WindowDoor"),
    ("host/osc_decoder.cpp", "OscDecoder::Decode"),
    ("host/osc_sender.cpp", "SplitHostPort"),
    ("host/terminal_command.cpp", "Number"),
    ("host/terminal_command.cpp", "Arity"),
    ("host/terminal_command.cpp", "ParseTerminalCommand"),
}
# fileformats/ and render/ are not listed: the audio thread never runs their code (the
# recorder hands its ring to a writer thread; render is offline).
AREAS = ["engine", "synth", "instruments", "host", "lv2"]
DEFINITION = re.compile(r"^(?:[\w:<>,*&~\[\] ]+?\s)?([\w:<>~]+)\s*\(")


def strip(line, in_block):
    """The code of a line without comments and string literals; and whether a /* */ is open."""
    out, i = [], 0
    while i < len(line):
        if in_block:
            end = line.find("*/", i)
            if end < 0:
                return "".join(out), True
            i, in_block = end + 2, False
        elif line.startswith("//", i):
            break
        elif line.startswith("/*", i):
            in_block, i = True, i + 2
        elif line[i] in "\"'":
            q, i = line[i], i + 1
            while i < len(line) and line[i] != q:
                i += 2 if line[i] == "\\" else 1
            i += 1
        else:
            out.append(line[i])
            i += 1
    return "".join(out), in_block


def throws(path):
    """(line number, enclosing function) of each throw statement in a file."""
    found, function, in_block = [], "?", False
    for n, raw in enumerate(open(path, encoding="utf-8"), 1):
        code, in_block = strip(raw.rstrip("\n"), in_block)
        # A definition starts at column 0 (or at 2 inside a class body in a header) and is
        # not a control statement.
        head = code[2:] if code.startswith("  ") and not code.startswith("   ") else code
        if head and not head[0].isspace() and not re.match(r"(if|for|while|switch|return|throw)\b", head):
            m = DEFINITION.match(re.sub(r"^\[\[\w+\]\]\s*", "", head))
            if m and not head.rstrip().endswith(";"):
                function = m.group(1)
        if re.search(r"\bthrow\b", code) and not re.search(r"\bthrow\s*\(\s*\)", code):
            found.append((n, function))
    return found


def main():
    root = sys.argv[1]
    listing = "--list" in sys.argv
    bad = 0
    for area in AREAS:
        folder = os.path.join(root, area)
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".cpp", ".h")):
                continue
            rel = os.path.join(area, name)
            for line, function in throws(os.path.join(folder, name)):
                ok = (rel, function) in CONTROL_PATH
                if listing or not ok:
                    print(f"{rel}:{line}: {function}: {'control path' if ok else 'NOT REVIEWED'}")
                bad += not ok
    if bad:
        print(f"{bad} throw statement(s) outside the reviewed control-path functions")
        return 1
    print("no throw outside the reviewed control-path functions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
