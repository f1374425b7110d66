// msd 0.09's objects for Pd vanilla, on Pd's own header (m_pd.h, Debian's puredata-dev): no
// flext. One source builds each of them: MSD_PD_NAME is the class (msd, msd2D, msd3D, msdND)
// and MSD_PD_DIMS its dimensions, 0 for msdND's creation argument (1 to 32). One inlet takes
// every message (pd/msd_object.h); the left outlet answers, the right one is msd's control.
#include <m_pd.h>

#include <new>
#include <string>
#include <vector>

#include "engine/defs.h"
#include "pd/msd_object.h"

#define MSD_PD_STR2(x) #x
#define MSD_PD_STR(x) MSD_PD_STR2(x)
#define MSD_PD_CAT2(a, b) a##b
#define MSD_PD_CAT(a, b) MSD_PD_CAT2(a, b)

namespace {

t_class* msdClass = nullptr;

// Pd takes every method as a function of no arguments and calls it with the right ones: the
// cast goes through void (*)(), which -Wcast-function-type allows.
template <typename To, typename From>
To PdMethod(From f) {
  return reinterpret_cast<To>(reinterpret_cast<void (*)()>(f));
}

struct PdMsd {
  t_object obj;
  t_outlet* answers;
  t_outlet* control;
  msd::pd::MsdObject* object;
};

void Send(PdMsd* x, int outlet, const char* selector, std::span<const msd::pd::OutAtom> atoms) {
  std::vector<t_atom> out(atoms.size());
  for (size_t i = 0; i < atoms.size(); ++i) {
    if (atoms[i].isNumber)
      SETFLOAT(&out[i], static_cast<t_float>(atoms[i].number));  // a Pd float, from a double
    else
      SETSYMBOL(&out[i], gensym(atoms[i].symbol.c_str()));
  }
  outlet_anything(outlet == 0 ? x->answers : x->control, gensym(selector),
                  static_cast<int>(out.size()), out.data());
}

void Anything(PdMsd* x, t_symbol* s, int argc, t_atom* argv) {
  std::vector<msd::MsdArg> args(static_cast<size_t>(argc));
  for (int i = 0; i < argc; ++i) {
    if (argv[i].a_type == A_FLOAT) {
      args[i].isNumber = true;
      args[i].number = atom_getfloat(&argv[i]);
    } else if (argv[i].a_type == A_SYMBOL) {
      args[i].text = atom_getsymbol(&argv[i])->s_name;
    } else {
      args[i].text = "?";
    }
  }
  try {
    x->object->Message(s->s_name, args);
  } catch (const std::exception& e) {
    pd_error(x, "%s: %s: %s", MSD_PD_STR(MSD_PD_NAME), s->s_name, e.what());
  }
}

void Bang(PdMsd* x) {
  Anything(x, gensym("bang"), 0, nullptr);
}

void* New(t_symbol*, int argc, t_atom* argv) {
  int dims = MSD_PD_DIMS;
  if (dims == 0) {  // [msdND N]
    const t_float n = argc > 0 ? atom_getfloat(argv) : 0;
    if (argc < 1 || n != static_cast<int>(n) || n < 1 || n > msd::kMaxDims) {
      pd_error(nullptr, "msdND: takes N, the dimensions, from 1 to %d", msd::kMaxDims);
      return nullptr;
    }
    dims = static_cast<int>(n);
  }
  auto* x = reinterpret_cast<PdMsd*>(pd_new(msdClass));
  x->answers = outlet_new(&x->obj, &s_anything);
  x->control = outlet_new(&x->obj, &s_anything);
  try {
    x->object = new msd::pd::MsdObject(
        dims, [x](int outlet, const char* sel, auto atoms) { Send(x, outlet, sel, atoms); });
  } catch (const std::exception& e) {
    pd_error(x, "%s: %s", MSD_PD_STR(MSD_PD_NAME), e.what());
    x->object = nullptr;
    pd_free(&x->obj.ob_pd);
    return nullptr;
  }
  return x;
}

void Free(PdMsd* x) {
  delete x->object;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) void MSD_PD_CAT(MSD_PD_NAME, _setup)() {
  msdClass = class_new(gensym(MSD_PD_STR(MSD_PD_NAME)), PdMethod<t_newmethod>(New),
                       PdMethod<t_method>(Free), sizeof(PdMsd), CLASS_DEFAULT, A_GIMME, A_NULL);
  class_addbang(msdClass, PdMethod<t_method>(Bang));
  class_addanything(msdClass, PdMethod<t_method>(Anything));
  post("%s: msdsynth's msd 0.09 object (%s)", MSD_PD_STR(MSD_PD_NAME),
       MSD_PD_DIMS == 0 ? "N dimensions" : MSD_PD_STR(MSD_PD_DIMS) "-D");
}
