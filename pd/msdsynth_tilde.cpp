// [msdsynth~ SCENE]: msdsynth's instruments as a Pd signal object (docs/pd.md). SCENE is a
// preset name or a scene file (.toml) or an msd script (.msd). It runs the same ScenePlayer
// as `msdsynth render`, block by block in Pd's DSP chain, so its outlets carry render's
// samples. `note N V`, `cc C V` and `bend V` (-8192..8191) are MIDI at the next block's first
// sample; every other message is an msd message to its model (CommandGate::Edit), and
// `get` answers on the last outlet. One signal outlet a channel of the scene.
#include <m_pd.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "instruments/edit/command_gate.h"
#include "instruments/play/scene_player.h"
#include "pd/msd_object.h"

namespace {

t_class* synthClass = nullptr;

template <typename To, typename From>
To PdMethod(From f) {  // through void (*)(), which -Wcast-function-type allows
  return reinterpret_cast<To>(reinterpret_cast<void (*)()>(f));
}

constexpr int kMaxBlock = 8192;   // Pd's largest block (block~), the player's room
constexpr int kMaxPending = 256;  // MIDI messages waiting for the next block

struct Synth {
  t_object obj;
  std::shared_ptr<const msd::Scene>* scene;
  msd::ScenePlayer* player;
  std::vector<float>* interleaved;
  std::array<msd::MidiMessage, kMaxPending>* pending;
  int pendingCount;
  int channels;
  double rate;
  std::vector<t_sample*>* outs;
  t_outlet* answers;
};

// msd's answers on the last outlet, named as msd names them (pd/msd_object.h): get in every
// form, the flat lists, and infosL's Mass and Link echoes (there is one answers outlet).
void SendAnswer(t_outlet* out, const char* selector, std::span<const msd::pd::OutAtom> atoms) {
  std::vector<t_atom> pd(atoms.size());
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    if (atoms[i].isNumber)
      SETFLOAT(&pd[i], static_cast<t_float>(atoms[i].number));
    else
      SETSYMBOL(&pd[i], gensym(atoms[i].symbol.c_str()));
  }
  outlet_anything(out, gensym(selector), static_cast<int>(pd.size()), pd.data());
}

void Midi(Synth* x, int status, int d1, int d2) {
  if (x->pendingCount >= kMaxPending) {
    pd_error(x, "msdsynth~: more than %d MIDI messages in one block", kMaxPending);
    return;
  }
  (*x->pending)[x->pendingCount++] = {0, static_cast<std::uint8_t>(status),
                                      static_cast<std::uint8_t>(std::clamp(d1, 0, 127)),
                                      static_cast<std::uint8_t>(std::clamp(d2, 0, 127))};
}

void Note(Synth* x, t_floatarg note, t_floatarg velocity) {
  Midi(x, velocity > 0 ? 0x90 : 0x80, static_cast<int>(note), static_cast<int>(velocity));
}
void Cc(Synth* x, t_floatarg cc, t_floatarg value) {
  Midi(x, 0xB0, static_cast<int>(cc), static_cast<int>(value));
}
void Bend(Synth* x, t_floatarg value) {
  const int v = std::clamp(static_cast<int>(value), -8192, 8191) + 8192;
  Midi(x, 0xE0, v & 0x7F, v >> 7);
}

std::string Text(t_symbol* s, int argc, t_atom* argv) {
  std::string text = s->s_name;
  char buf[MAXPDSTRING];
  for (int i = 0; i < argc; ++i) {
    atom_string(&argv[i], buf, sizeof buf);
    text += ' ';
    text += buf;
  }
  return text;
}

void Message(Synth* x, t_symbol* s, int argc, t_atom* argv) {
  try {
    x->player->CollectEdits();
    const std::string text = Text(s, argc, argv);
    const std::string_view verb = s->s_name;
    if (verb == "get" || verb == "infosL" || (verb.starts_with("masses") && verb.ends_with("L"))) {
      const msd::MsdMessage m = msd::ParseMsdText(text, x->player->Dims());
      const msd::pd::OutFn out = [x](int, const char* selector,
                                     std::span<const msd::pd::OutAtom> atoms) {
        SendAnswer(x->answers, selector, atoms);
      };
      msd::pd::MsdOutletSink sink(out);
      for (const msd::MsdOp& op : x->player->ResolveAnswers(m)) x->player->Answer(op, sink);
      return;
    }
    // Through the one gate every door uses (instruments/edit/command_gate.h): Pd runs messages
    // and DSP on one thread, so its post is Apply itself, which always takes it; no tick budget
    // (Pd's own clock).
    msd::CommandGate gate(*x->player, [x](const msd::SceneCommand& c, std::int64_t) {
      x->player->Apply(c);
      return true;
    });
    if (const std::string why = gate.Edit(text); !why.empty())
      pd_error(x, "msdsynth~: %s", why.c_str());
  } catch (const std::exception& e) {
    pd_error(x, "msdsynth~: %s", e.what());
  }
}

t_int* Perform(t_int* w) {
  auto* x = reinterpret_cast<Synth*>(w[1]);
  const int n = static_cast<int>(w[2]);
  std::span<float> out(x->interleaved->data(), static_cast<size_t>(n * x->channels));
  x->player->Process(
      std::span<const msd::MidiMessage>(x->pending->data(), static_cast<size_t>(x->pendingCount)),
      out, n);
  x->pendingCount = 0;
  for (int c = 0; c < x->channels; ++c) {
    t_sample* o = (*x->outs)[static_cast<size_t>(c)];
    for (int i = 0; i < n; ++i) o[i] = out[static_cast<size_t>(i * x->channels + c)];
  }
  return w + 3;
}

void Dsp(Synth* x, t_signal** sp) {
  const int n = sp[0]->s_n;
  if (n > kMaxBlock) {
    pd_error(x, "msdsynth~: a block of %d frames; at most %d", n, kMaxBlock);
    return;
  }
  if (sp[0]->s_sr != x->rate) {  // the player ticks at the sample rate it was built for
    try {
      auto* player = new msd::ScenePlayer(*x->scene, sp[0]->s_sr, kMaxBlock);
      player->SkipGestures();
      delete x->player;
      x->player = player;
      x->rate = sp[0]->s_sr;
    } catch (const std::exception& e) {
      pd_error(x, "msdsynth~: %s", e.what());
    }
  }
  for (int c = 0; c < x->channels; ++c) (*x->outs)[static_cast<size_t>(c)] = sp[c]->s_vec;
  dsp_add(Perform, 2, x, static_cast<t_int>(n));
}

void* New(t_symbol* name) {
  if (!name || !*name->s_name) {
    pd_error(nullptr, "msdsynth~: takes SCENE, a preset name or a scene file");
    return nullptr;
  }
  std::shared_ptr<const msd::Scene> scene;
  std::unique_ptr<msd::ScenePlayer> player;
  try {
    scene = msd::LoadScene(name->s_name);
    player = std::make_unique<msd::ScenePlayer>(scene, sys_getsr(), kMaxBlock);
    // Played by the patch, as render --midi and the LV2 plugin are: the scene's demo gestures
    // ([[gesture]]) are not played (they were, on main before issue 26's last part: the
    // comparison with render failed 50 ms in, where bell's demo plays its first note).
    player->SkipGestures();
  } catch (const std::exception& e) {
    pd_error(nullptr, "msdsynth~: %s", e.what());
    return nullptr;
  }
  auto* x = reinterpret_cast<Synth*>(pd_new(synthClass));
  x->channels = player->Channels();
  x->rate = sys_getsr();
  x->scene = new std::shared_ptr<const msd::Scene>(std::move(scene));
  x->player = player.release();
  x->interleaved = new std::vector<float>(static_cast<size_t>(kMaxBlock * x->channels));
  x->pending = new std::array<msd::MidiMessage, kMaxPending>();
  x->pendingCount = 0;
  x->outs = new std::vector<t_sample*>(static_cast<size_t>(x->channels));
  for (int c = 0; c < x->channels; ++c) outlet_new(&x->obj, &s_signal);
  x->answers = outlet_new(&x->obj, &s_anything);
  return x;
}

void Free(Synth* x) {
  delete x->player;
  delete x->scene;
  delete x->interleaved;
  delete x->pending;
  delete x->outs;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void msdsynth_tilde_setup() {
  synthClass = class_new(gensym("msdsynth~"), PdMethod<t_newmethod>(New), PdMethod<t_method>(Free),
                         sizeof(Synth), CLASS_DEFAULT, A_DEFSYMBOL,
                         A_NULL);  // one inlet, for messages: the object takes no signal
  class_addmethod(synthClass, PdMethod<t_method>(Dsp), gensym("dsp"), A_CANT, A_NULL);
  class_addmethod(synthClass, PdMethod<t_method>(Note), gensym("note"), A_FLOAT, A_FLOAT, A_NULL);
  class_addmethod(synthClass, PdMethod<t_method>(Cc), gensym("cc"), A_FLOAT, A_FLOAT, A_NULL);
  class_addmethod(synthClass, PdMethod<t_method>(Bend), gensym("bend"), A_FLOAT, A_NULL);
  class_addanything(synthClass, PdMethod<t_method>(Message));
}
