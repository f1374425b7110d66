#include "tests/lv2/lilv_test_host.h"

#include <lv2/atom/forge.h>
#include <lv2/atom/util.h>
#include <lv2/log/log.h>
#include <lv2/midi/midi.h>
#include <lv2/patch/patch.h>
#include <lv2/presets/presets.h>
#include <lv2/state/state.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace msd::lv2test {

// A queue of byte messages with its room allocated up front (schedule_work and respond are
// called on the audio side).
struct TestInstance::Queue {
  static constexpr std::size_t kSlot = 4096;
  std::vector<std::vector<std::uint8_t>> slots =
      std::vector<std::vector<std::uint8_t>>(256, std::vector<std::uint8_t>(kSlot));
  std::vector<std::uint32_t> sizes = std::vector<std::uint32_t>(256);
  std::size_t head = 0, count = 0;
  bool Push(std::uint32_t size, const void* data) {
    if (size > kSlot || count == slots.size()) return false;
    const std::size_t at = (head + count) % slots.size();
    std::memcpy(slots[at].data(), data, size);
    sizes[at] = size;
    ++count;
    return true;
  }
  bool Pop(std::vector<std::uint8_t>& out, std::uint32_t& size) {
    if (count == 0) return false;
    size = sizes[head];
    std::memcpy(out.data(), slots[head].data(), size);
    head = (head + 1) % slots.size();
    --count;
    return true;
  }
};

PluginWorld::PluginWorld(const std::string& bundleDir, const char* pluginUri) {
  map_ = {this, MapUri};
  unmap_ = {this, UnmapUrid};
  world_ = lilv_world_new();
  std::string dir = bundleDir;
  if (dir.empty() || dir.back() != '/') dir += '/';
  LilvNode* bundle = lilv_new_file_uri(world_, nullptr, dir.c_str());
  lilv_world_load_bundle(world_, bundle);
  lilv_node_free(bundle);
  LilvNode* uri = lilv_new_uri(world_, pluginUri);
  plugin_ = lilv_plugins_get_by_uri(lilv_world_get_all_plugins(world_), uri);
  lilv_node_free(uri);
  if (!plugin_) throw std::runtime_error("no plugin " + std::string(pluginUri) + " in " + dir);
  for (const std::string& p : Presets()) {
    LilvNode* n = lilv_new_uri(world_, p.c_str());
    lilv_world_load_resource(world_, n);
    lilv_node_free(n);
  }
}

PluginWorld::~PluginWorld() {
  lilv_world_free(world_);
}

LV2_URID PluginWorld::Urid(const std::string& uri) {
  auto it = ids_.find(uri);
  if (it != ids_.end()) return it->second;
  uris_.push_back(uri);
  const auto id = static_cast<LV2_URID>(uris_.size());
  ids_.emplace(uri, id);
  return id;
}

LV2_URID PluginWorld::MapUri(LV2_URID_Map_Handle h, const char* uri) {
  return static_cast<PluginWorld*>(h)->Urid(uri);
}

const char* PluginWorld::UnmapUrid(LV2_URID_Unmap_Handle h, LV2_URID urid) {
  auto* w = static_cast<PluginWorld*>(h);
  return urid >= 1 && urid <= w->uris_.size() ? w->uris_[urid - 1].c_str() : nullptr;
}

std::vector<std::string> PluginWorld::Presets() const {
  std::vector<std::string> out;
  LilvNode* cls = lilv_new_uri(world_, LV2_PRESETS__Preset);
  LilvNodes* nodes = lilv_plugin_get_related(plugin_, cls);
  LILV_FOREACH(nodes, i, nodes) out.emplace_back(lilv_node_as_uri(lilv_nodes_get(nodes, i)));
  lilv_nodes_free(nodes);
  lilv_node_free(cls);
  std::sort(out.begin(), out.end());
  return out;
}

TestInstance::TestInstance(PluginWorld& world, double rate, int maxBlock)
    : world_(world),
      rate_(rate),
      jobs_(std::make_unique<Queue>()),
      responses_(std::make_unique<Queue>()),
      responseBuf_(Queue::kSlot),
      maxBlock_(maxBlock) {
  schedule_ = {this, Schedule};
  log_feature_ = {this, LogPrintf, LogVprintf};
  featureStore_ = {{LV2_URID__map, world.Map()},
                   {LV2_URID__unmap, world.Unmap()},
                   {LV2_WORKER__schedule, &schedule_},
                   {LV2_LOG__log, &log_feature_}};
  for (auto& f : featureStore_) features_.push_back(&f);
  features_.push_back(nullptr);
  instance_ = lilv_plugin_instantiate(world.Plugin(), rate, features_.data());
  if (!instance_) throw std::runtime_error("the plugin did not instantiate");
  worker_ = static_cast<const LV2_Worker_Interface*>(
      lilv_instance_get_extension_data(instance_, LV2_WORKER__interface));
  if (!worker_) throw std::runtime_error("the plugin has no worker interface");

  const LilvPlugin* plugin = world.Plugin();
  const std::uint32_t n = lilv_plugin_get_num_ports(plugin);
  controls_.assign(n, 0.0f);
  std::vector<float> defaults(n, 0.0f);
  lilv_plugin_get_port_ranges_float(plugin, nullptr, nullptr, defaults.data());
  outL_.resize(maxBlock);
  outR_.resize(maxBlock);
  in_.assign(65536, 0);
  notify_.assign(65536, 0);
  LilvNode* control = lilv_new_uri(world.World(), LV2_CORE__ControlPort);
  for (std::uint32_t i = 0; i < n; ++i) {
    const LilvPort* port = lilv_plugin_get_port_by_index(plugin, i);
    const std::string symbol = lilv_node_as_string(lilv_port_get_symbol(plugin, port));
    if (symbol == "midi_in") {
      lilv_instance_connect_port(instance_, i, in_.data());
    } else if (symbol == "notify") {
      lilv_instance_connect_port(instance_, i, notify_.data());
    } else if (symbol == "out_l") {
      lilv_instance_connect_port(instance_, i, outL_.data());
    } else if (symbol == "out_r") {
      lilv_instance_connect_port(instance_, i, outR_.data());
    } else if (symbol.starts_with("out_")) {  // instrument-16: out_1 .. out_16, in order
      outN_.emplace_back(maxBlock, 0.0f);
      heard_.emplace_back();
      lilv_instance_connect_port(instance_, i, outN_.back().data());
    } else if (lilv_port_is_a(plugin, port, control)) {
      controls_[i] = defaults[i];
      controlIndex_[symbol] = i;
      lilv_instance_connect_port(instance_, i, &controls_[i]);
    }
  }
  lilv_node_free(control);
}

TestInstance::~TestInstance() {
  lilv_instance_free(instance_);
}

void TestInstance::Activate() {
  lilv_instance_activate(instance_);
}
void TestInstance::Deactivate() {
  lilv_instance_deactivate(instance_);
}

void TestInstance::SetControl(const std::string& symbol, float value) {
  controls_.at(controlIndex_.at(symbol)) = value;
}

namespace {
void AppendEvent(std::vector<std::uint8_t>& buf, std::uint32_t& used, std::uint32_t frame,
                 std::uint32_t type, const void* body, std::uint32_t size) {
  const std::size_t at = sizeof(LV2_Atom_Sequence) + used;
  const std::size_t need = sizeof(LV2_Atom_Event) + lv2_atom_pad_size(size);
  if (at + need > buf.size()) throw std::runtime_error("test host: input buffer full");
  auto* ev = reinterpret_cast<LV2_Atom_Event*>(buf.data() + at);
  ev->time.frames = frame;
  ev->body.size = size;
  ev->body.type = type;
  std::memcpy(ev + 1, body, size);
  used += static_cast<std::uint32_t>(need);
}
}  // namespace

void TestInstance::QueueMidi(std::uint32_t frame, std::uint8_t status, std::uint8_t d1,
                             std::uint8_t d2) {
  const std::uint8_t msg[3] = {status, d1, d2};
  AppendEvent(in_, inUsed_, frame, world_.Urid(LV2_MIDI__MidiEvent), msg, 3);
}

void TestInstance::QueuePatchSet(const std::string& property, const std::string& value, bool path) {
  std::vector<std::uint8_t> tmp(8192);
  LV2_Atom_Forge forge;
  lv2_atom_forge_init(&forge, world_.Map());
  lv2_atom_forge_set_buffer(&forge, tmp.data(), tmp.size());
  LV2_Atom_Forge_Frame frame;
  lv2_atom_forge_object(&forge, &frame, 0, world_.Urid(LV2_PATCH__Set));
  lv2_atom_forge_key(&forge, world_.Urid(LV2_PATCH__property));
  lv2_atom_forge_urid(&forge, world_.Urid(property));
  lv2_atom_forge_key(&forge, world_.Urid(LV2_PATCH__value));
  if (path)
    lv2_atom_forge_path(&forge, value.c_str(), static_cast<std::uint32_t>(value.size()));
  else
    lv2_atom_forge_string(&forge, value.c_str(), static_cast<std::uint32_t>(value.size()));
  lv2_atom_forge_pop(&forge, &frame);
  const auto* atom = reinterpret_cast<const LV2_Atom*>(tmp.data());
  AppendEvent(in_, inUsed_, 0, atom->type, atom + 1, atom->size);
}

void TestInstance::Run(int frames, std::vector<float>* left, std::vector<float>* right) {
  if (frames > maxBlock_) throw std::runtime_error("test host: block larger than its buffers");
  auto* seq = reinterpret_cast<LV2_Atom_Sequence*>(in_.data());
  seq->atom.type = world_.Urid(LV2_ATOM__Sequence);
  seq->atom.size = sizeof(LV2_Atom_Sequence_Body) + inUsed_;
  seq->body.unit = 0;
  seq->body.pad = 0;
  auto* out = reinterpret_cast<LV2_Atom_Sequence*>(notify_.data());
  out->atom.type = world_.Urid(LV2_ATOM__Chunk);
  out->atom.size = static_cast<std::uint32_t>(notify_.size() - sizeof(LV2_Atom));
  if (hooks_.enter) hooks_.enter();
  lilv_instance_run(instance_, static_cast<std::uint32_t>(frames));
  DeliverResponses();
  if (hooks_.leave) hooks_.leave();
  inUsed_ = 0;
  ReadNotify();
  if (left) left->insert(left->end(), outL_.begin(), outL_.begin() + frames);
  if (right) right->insert(right->end(), outR_.begin(), outR_.begin() + frames);
  for (std::size_t k = 0; k < outN_.size(); ++k)
    heard_[k].insert(heard_[k].end(), outN_[k].begin(), outN_[k].begin() + frames);
  RunJobs();
}

void TestInstance::Settle() {
  for (int guard = 0; guard < 100 && (jobs_->count > 0 || responses_->count > 0); ++guard) {
    RunJobs();
    DeliverResponses();
  }
}

void TestInstance::Render(double seconds, int block,
                          const std::vector<render::TimedMidiEvent>& midi, std::vector<float>& left,
                          std::vector<float>& right) {
  const auto total = static_cast<std::int64_t>(std::llround(seconds * rate_));
  std::size_t next = 0;
  left.reserve(left.size() + total);
  right.reserve(right.size() + total);
  for (std::int64_t start = 0; start < total; start += block) {
    const int frames = static_cast<int>(std::min<std::int64_t>(block, total - start));
    while (next < midi.size()) {
      const auto at = static_cast<std::int64_t>(std::llround(midi[next].seconds * rate_));
      if (at >= start + frames) break;
      const auto& e = midi[next++];
      QueueMidi(static_cast<std::uint32_t>(std::max<std::int64_t>(0, at - start)), e.status,
                e.data1, e.data2);
    }
    Run(frames, &left, &right);
  }
}

LV2_Worker_Status TestInstance::Schedule(LV2_Worker_Schedule_Handle h, std::uint32_t size,
                                         const void* data) {
  return static_cast<TestInstance*>(h)->jobs_->Push(size, data) ? LV2_WORKER_SUCCESS
                                                                : LV2_WORKER_ERR_NO_SPACE;
}

LV2_Worker_Status TestInstance::Respond(LV2_Worker_Respond_Handle h, std::uint32_t size,
                                        const void* data) {
  return static_cast<TestInstance*>(h)->responses_->Push(size, data) ? LV2_WORKER_SUCCESS
                                                                     : LV2_WORKER_ERR_NO_SPACE;
}

void TestInstance::RunJobs() {
  std::vector<std::uint8_t> buf(Queue::kSlot);
  std::uint32_t size = 0;
  while (jobs_->Pop(buf, size))
    worker_->work(lilv_instance_get_handle(instance_), Respond, this, size, buf.data());
}

void TestInstance::DeliverResponses() {
  // Audio side: into a buffer allocated up front.
  std::uint32_t size = 0;
  LV2_Handle h = lilv_instance_get_handle(instance_);
  while (responses_->Pop(responseBuf_, size)) worker_->work_response(h, size, responseBuf_.data());
  if (worker_->end_run) worker_->end_run(h);
}

void TestInstance::ReadNotify() {
  const auto* seq = reinterpret_cast<const LV2_Atom_Sequence*>(notify_.data());
  if (seq->atom.type != world_.Urid(LV2_ATOM__Sequence)) return;
  LV2_ATOM_SEQUENCE_FOREACH(seq, ev) {
    if (ev->body.type != world_.Urid(LV2_ATOM__Object)) continue;
    const auto* obj = reinterpret_cast<const LV2_Atom_Object*>(&ev->body);
    const LV2_Atom* value = nullptr;
    lv2_atom_object_get(obj, world_.Urid(LV2_PATCH__value), &value, 0);
    if (value)
      notifyLog_ += std::string(static_cast<const char*>(LV2_ATOM_BODY_CONST(value))) + "\n";
  }
}

int TestInstance::LogPrintf(void* h, LV2_URID type, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  const int n = LogVprintf(h, type, fmt, ap);
  va_end(ap);
  return n;
}

int TestInstance::LogVprintf(void* h, LV2_URID, const char* fmt, va_list ap) {
  char line[4096];
  const int n = std::vsnprintf(line, sizeof line, fmt, ap);
  std::fputs(line, stderr);
  static_cast<TestInstance*>(h)->log_.emplace_back(line);
  return n;
}

void TestInstance::SetPortValue(const char* symbol, void* user, const void* value,
                                std::uint32_t size, std::uint32_t) {
  auto* self = static_cast<TestInstance*>(user);
  auto it = self->controlIndex_.find(symbol);
  if (it != self->controlIndex_.end() && size == sizeof(float))
    std::memcpy(&self->controls_[it->second], value, sizeof(float));
}

const void* TestInstance::GetPortValue(const char* symbol, void* user, std::uint32_t* size,
                                       std::uint32_t* type) {
  auto* self = static_cast<TestInstance*>(user);
  auto it = self->controlIndex_.find(symbol);
  if (it == self->controlIndex_.end()) return nullptr;
  *size = sizeof(float);
  *type = self->world_.Urid(LV2_ATOM__Float);
  return &self->controls_[it->second];
}

void TestInstance::RestorePreset(const std::string& presetUri) {
  LilvNode* node = lilv_new_uri(world_.World(), presetUri.c_str());
  LilvState* state = lilv_state_new_from_world(world_.World(), world_.Map(), node);
  lilv_node_free(node);
  if (!state) throw std::runtime_error("no preset " + presetUri);
  Restore(state);
  lilv_state_free(state);
}

void TestInstance::Restore(const LilvState* state) {
  lilv_state_restore(state, instance_, SetPortValue, this, 0, features_.data());
}

LilvState* TestInstance::SaveState(const std::string& dir) {
  LilvState* state = lilv_state_new_from_instance(
      // As jalv saves: files outside the state's folder are linked into it (lilv, given no
      // link folder, would replace the file itself by a link).
      world_.Plugin(), instance_, world_.Map(), nullptr, dir.c_str(), dir.c_str(), dir.c_str(),
      GetPortValue, this, LV2_STATE_IS_POD | LV2_STATE_IS_PORTABLE, features_.data());
  if (!state) throw std::runtime_error("the plugin's state did not save");
  if (lilv_state_save(world_.World(), world_.Map(), world_.Unmap(), state, nullptr, dir.c_str(),
                      "state.ttl") != 0)
    throw std::runtime_error("lilv_state_save failed in " + dir);
  lilv_state_free(state);
  const std::string file = dir + "/state.ttl";
  LilvState* back = lilv_state_new_from_file(world_.World(), world_.Map(), nullptr, file.c_str());
  if (!back) throw std::runtime_error("cannot read back " + file);
  return back;
}

}  // namespace msd::lv2test
