"""The learner's exported policy.pt (format "lwm-actor-2", docs/learning-reference.md "The exported policy
(Python)", written by plugins/learner/sac_dpo/actor_export.cpp) as a torch policy.

Needs torch (Debian: python3-torch); the rest of lwm does not."""
import numpy as np

FORMAT = "lwm-actor-2"


def _mlp(torch, state, prefix, width_in, out, hidden, layers, layer_norm=False):
    nn = torch.nn
    mods, w = [], width_in
    for _ in range(layers):
        mods.append(nn.Linear(w, hidden))
        if layer_norm:
            mods.append(nn.LayerNorm(hidden))
        mods.append(nn.ReLU())
        w = hidden
    net = nn.Sequential(*mods, nn.Linear(w, out))
    net.load_state_dict({k[len(prefix):]: v for k, v in state.items() if k.startswith(prefix)})
    net.eval()
    return net


class _Gaussian:
    """obs -> (mu, log_std) of the pre-tanh Gaussian of one network, or of an ensemble's: the
    moment-matched Gaussian of its members (mean of the means; variance the mean of sigma^2 + mu^2
    less the mean squared, log sigma at most log_std_max), as the C++ learner's
    ensemble_gaussian."""

    def __init__(self, torch, states, width_in, act_dim, hidden, layers, log_std_min, log_std_max):
        self._torch = torch
        self.nets = [_mlp(torch, sd, "net.", width_in, 2 * act_dim, hidden, layers) for sd in states]
        self.act_dim, self.log_std_min, self.log_std_max = act_dim, log_std_min, log_std_max

    def __call__(self, z):
        torch, outs = self._torch, []
        for net in self.nets:
            out = net(z)
            raw = out[..., self.act_dim :]
            log_std = self.log_std_min + 0.5 * (self.log_std_max - self.log_std_min) * (torch.tanh(raw) + 1.0)
            outs.append((out[..., : self.act_dim], log_std))
        if len(outs) == 1:
            return outs[0]
        mu = sum(m for m, _ in outs) / len(outs)
        second = sum(torch.exp(2.0 * ls) + m * m for m, ls in outs) / len(outs)
        var = torch.clamp(second - mu * mu, min=1e-30)
        return mu, torch.clamp(0.5 * torch.log(var), max=self.log_std_max)


class _ChunkMemory:
    """ACT's temporal ensemble of a chunked expert within one episode, as the C++ learner's
    ChunkMemory (plugins/learner/sac_dpo/action_chunks.cpp): the action at step t is the mean of
    what the predictions made at steps t-chunk+1 .. t say for step t, oldest first."""

    def __init__(self, torch, chunk):
        self._torch, self.chunk, self.made = torch, chunk, []

    def next(self, t, prediction):
        self.made = [(s, p) for s, p in self.made if s > t - self.chunk] + [(t, prediction)]
        total = self._torch.zeros(prediction.shape[1], dtype=prediction.dtype)
        for s, p in self.made:
            total = total + p[t - s]
        return total / float(len(self.made))


class Policy:
    """The policy: tanh(mu) of the actor, or a draw tanh(mu + sigma * eps) when the file says
    "sample" (the learner's act_mode), IBRL's choice against the expert's tanh(mu_E) when the file
    carries one, held channels at their values, mapped into the task's action box. Draws come from
    the policy's own torch generator (``seed``, and ``reset(seed)``); they are not the C++
    learner's draws. A chunked expert (the file's "chunk" or "expert_chunk") acts in an episode
    with the temporal ensemble of its predictions.

    ``policy(obs)`` acts in an episode and keeps what the inputs need (the previous normalised
    action, the steps taken, a chunked expert's predictions); call ``reset()`` at every episode
    start. ``act(inputs)`` maps full network inputs (rows: observation [, previous normalised
    action] [, steps / horizon]) to normalised actions, statelessly (a chunked expert's first
    action)."""

    def __init__(self, d, seed=0):
        import torch
        if d.get("format") != FORMAT:
            raise ValueError(f"not an lwm policy: format {d.get('format')!r}, expected {FORMAT!r}")
        self._torch = torch
        self.raw = d
        self.input_dim = int(d["obs_dim"])  # what the networks see, extra inputs included
        self.act_dim = int(d["act_dim"])
        self.prev_action_input = bool(d.get("prev_action_input", False))
        self.time_input = bool(d.get("time_input", False))
        self.horizon = int(d.get("horizon", 0))
        self.obs_dim = self.input_dim - (self.act_dim if self.prev_action_input else 0) - (1 if self.time_input else 0)
        if self.time_input and self.horizon <= 0:
            raise ValueError("the policy takes time_input but records no horizon")
        h, n = int(d["hidden"]), int(d["layers"])
        self.obs_mean = d["obs_mean"].float()
        self.obs_scale = d["obs_scale"].float()
        self.low = d["action_low"].double().numpy()
        self.high = d["action_high"].double().numpy()
        self.held_channels = [int(c) for c in d.get("held_channels", torch.zeros(0, dtype=torch.int64)).tolist()]
        self.held_values = [float(v) for v in d.get("held_values", torch.zeros(0)).tolist()]
        self.sample = bool(d.get("sample", False))
        self.log_std_min = float(d["log_std_min"])
        self.log_std_max = float(d["log_std_max"])
        self.chunk = int(d.get("chunk", 1))  # the policy is a chunked expert
        self.expert_chunk = int(d.get("expert_chunk", 1))  # IBRL's expert is
        self.actor = _Gaussian(torch, [d["state_dict"]] + list(d.get("ensemble", [])), self.input_dim,
                               self.act_dim * self.chunk, h, n, self.log_std_min, self.log_std_max)
        self._gen = torch.Generator().manual_seed(seed)
        self.ibrl = d.get("select") == "ibrl"
        if self.ibrl:
            ln = bool(d.get("critic_layer_norm", False))
            self.expert = _Gaussian(torch, [d["expert_state_dict"]] + list(d.get("expert_ensemble", [])),
                                    self.input_dim, self.act_dim * self.expert_chunk, h, n,
                                    float(d.get("expert_log_std_min", -2.0)), self.log_std_max)
            cs = d["critic_state_dict"]
            self.q1 = _mlp(torch, cs, "q1.", self.input_dim + self.act_dim, 1, h, n, ln)
            self.q2 = _mlp(torch, cs, "q2.", self.input_dim + self.act_dim, 1, h, n, ln)
        self.reset()

    def reset(self, seed=None):
        """At an episode's start: no previous action, no steps taken; a seed restarts the draws."""
        if seed is not None:
            self._gen.manual_seed(seed)
        self._prev = np.zeros(self.act_dim)
        self._elapsed = 0
        self._memory = _ChunkMemory(self._torch, max(self.chunk, self.expert_chunk))

    def inputs(self, obs, prev=None, elapsed=0):
        """The network input for one observation: [obs, previous normalised action, elapsed / horizon]."""
        obs = np.asarray(obs, dtype=np.float64)
        if obs.shape != (self.obs_dim,):
            raise ValueError(f"observation has shape {obs.shape}; the policy takes ({self.obs_dim},)")
        parts = [obs]
        if self.prev_action_input:
            parts.append(np.zeros(self.act_dim) if prev is None else np.asarray(prev, dtype=np.float64))
        if self.time_input:
            parts.append(np.array([elapsed / self.horizon]))
        return np.concatenate(parts)

    def _chunked(self, a, chunk, t):
        """A chunked expert's action from its output a: the episode's memory at step t (t None:
        its first action)."""
        if chunk == 1:
            return a
        if t is None:
            return a[..., : self.act_dim]
        return self._memory.next(t, a.reshape(chunk, self.act_dim))

    def act(self, x, t=None):
        """Normalised actions in [-1, 1] for network inputs x (one row or a batch); with t, x is
        the episode's step t and a chunked expert acts with the episode's memory."""
        torch = self._torch
        with torch.no_grad():
            z = (torch.as_tensor(np.asarray(x), dtype=torch.float32) - self.obs_mean) * self.obs_scale
            mu, log_std = self.actor(z)
            if self.sample:
                mu = mu + torch.exp(log_std) * torch.randn(mu.shape, generator=self._gen)
            a = self._chunked(torch.tanh(mu), self.chunk, t)
            if self.ibrl:
                e = self._chunked(torch.tanh(self.expert(z)[0]), self.expert_chunk, t)

                def q(u):
                    zu = torch.cat([z, u], -1)
                    return torch.min(self.q1(zu), self.q2(zu))

                a = torch.where(q(e) > q(a), e, a)
            a = a.double().numpy().copy()
        for c, v in zip(self.held_channels, self.held_values):
            a[..., c] = v
        return a

    def to_box(self, a):
        """Normalised actions mapped affinely onto the task's action box."""
        return self.low + (np.asarray(a) + 1.0) * (self.high - self.low) / 2.0

    def __call__(self, obs):
        """The action (in the task's action box) for the episode's next observation."""
        self.last_input = self.inputs(obs, self._prev, self._elapsed)
        a = self.act(self.last_input, self._elapsed)
        self._prev = a
        self._elapsed += 1
        return self.to_box(a)


def load_policy(path):
    """Reads a policy.pt (torch.load) into a Policy."""
    import torch
    try:
        d = torch.load(str(path), map_location="cpu")
    except FileNotFoundError:
        raise
    except Exception as e:  # a file torch cannot read: say which
        raise ValueError(f"{path}: not a torch file lwm wrote ({e})") from e
    if not isinstance(d, dict):
        raise ValueError(f"{path}: holds a {type(d).__name__}, not an lwm policy dict")
    return Policy(d)
