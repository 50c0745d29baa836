/* facekit servo protocol core; see protocol_core.h and docs/protocol.md. */
#include "protocol_core.h"

#include <string.h>

enum { STATE_SYNC0 = 0, STATE_SYNC1 = 1, STATE_BODY = 2 };

#define HELLO_REPLY_LENGTH 9u
#define STATUS_LENGTH 16u
#define LIMIT_RECORD 8u

static uint16_t read_u16(const uint8_t *p) { return (uint16_t)(p[0] | ((uint16_t)p[1] << 8)); }

static void write_u16(uint8_t *p, uint16_t v) {
    p[0] = (uint8_t)(v & 0xFFu);
    p[1] = (uint8_t)(v >> 8);
}

static void write_u32(uint8_t *p, uint32_t v) {
    write_u16(p, (uint16_t)(v & 0xFFFFu));
    write_u16(p + 2, (uint16_t)(v >> 16));
}

static void bump(uint16_t *counter) {
    if (*counter != 0xFFFFu) {
        (*counter)++;
    }
}

uint16_t fk_crc16(const uint8_t *data, size_t length) {
    uint16_t crc = 0xFFFFu;
    for (size_t i = 0; i < length; i++) {
        crc ^= (uint16_t)((uint16_t)data[i] << 8);
        for (int bit = 0; bit < 8; bit++) {
            crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
        }
    }
    return crc;
}

size_t fk_encode_frame(uint8_t type, uint16_t seq, const uint8_t *payload, uint16_t length,
                       uint8_t *out, size_t cap) {
    size_t total = FK_HEADER_SIZE + (size_t)length + FK_CRC_SIZE;
    if (length > FK_MAX_PAYLOAD || total > cap) {
        return 0;
    }
    out[0] = FK_SYNC0;
    out[1] = FK_SYNC1;
    out[2] = FK_PROTOCOL_VERSION;
    out[3] = type;
    write_u16(out + 4, seq);
    write_u16(out + 6, length);
    if (length) {
        memcpy(out + FK_HEADER_SIZE, payload, length);
    }
    /* the CRC covers everything after the sync bytes */
    write_u16(out + FK_HEADER_SIZE + length, fk_crc16(out + 2, FK_HEADER_SIZE - 2 + length));
    return total;
}

void fk_core_init(fk_core_t *core, uint32_t now_ms, uint8_t channels) {
    memset(core, 0, sizeof(*core));
    core->channels = channels == 0 ? 1u : (channels > FK_MAX_CHANNELS ? FK_MAX_CHANNELS : channels);
    core->state = STATE_SYNC0;
    core->now_ms = now_ms;
    core->last_tick_ms = now_ms;
    core->last_command_ms = now_ms;
    core->last_byte_ms = now_ms;
    core->watchdog_ms = FK_DEFAULT_WATCHDOG_MS;
    core->ease_ms = FK_DEFAULT_EASE_MS;
}

static uint16_t clamp_u16(uint16_t v, uint16_t lo, uint16_t hi) {
    return v < lo ? lo : (v > hi ? hi : v);
}

size_t fk_core_status_frame(const fk_core_t *core, uint16_t seq, uint8_t *out, size_t cap) {
    uint8_t p[STATUS_LENGTH];
    write_u16(p, core->ack_seq);
    p[2] = core->flags;
    p[3] = core->last_error;
    write_u16(p + 4, core->crc_errors);
    write_u16(p + 6, core->rejected);
    write_u16(p + 8, core->clamped);
    write_u16(p + 10, core->frames_ok);
    write_u32(p + 12, core->now_ms);
    return fk_encode_frame(FK_MSG_STATUS, seq, p, STATUS_LENGTH, out, cap);
}

static size_t reject(fk_core_t *core, uint8_t error, uint8_t *reply, size_t cap) {
    bump(&core->rejected);
    core->last_error = error;
    return fk_core_status_frame(core, read_u16(core->frame + 4), reply, cap);
}

static void target_neutral(fk_core_t *core) {
    for (unsigned ch = 0; ch < FK_MAX_CHANNELS; ch++) {
        if (core->active[ch]) {
            core->target_us[ch] = core->limits[ch].neutral_us;
        }
    }
}

/* Handlers return FK_ERR_NONE or the reason the frame is refused (then nothing changed). */
static uint8_t handle_set_pulses(fk_core_t *core, const uint8_t *p, uint16_t n) {
    if (n < 2) {
        return FK_ERR_LENGTH;
    }
    unsigned first = p[0], count = p[1];
    if (n != 2u + 2u * count) {
        return FK_ERR_LENGTH;
    }
    if (first + count > core->channels) {
        return FK_ERR_CHANNEL;
    }
    if (core->flags & FK_FLAG_ESTOP) {
        return FK_ERR_ESTOP;
    }
    for (unsigned i = 0; i < count; i++) {
        if (read_u16(p + 2 + 2 * i) != 0 && !core->configured[first + i]) {
            return FK_ERR_NO_LIMITS;
        }
    }
    core->flags &= (uint8_t)~FK_FLAG_CLAMPED;
    for (unsigned i = 0; i < count; i++) {
        unsigned ch = first + i;
        uint16_t value = read_u16(p + 2 + 2 * i);
        if (value == 0) {
            continue; /* 0: leave this channel as it is */
        }
        const fk_limits_t *lim = &core->limits[ch];
        uint16_t safe = clamp_u16(value, lim->min_us, lim->max_us);
        if (safe != value) {
            bump(&core->clamped);
            core->flags |= FK_FLAG_CLAMPED;
        }
        if (!core->active[ch]) {
            /* a servo that was off is assumed to rest at neutral: start there and slew */
            core->active[ch] = 1;
            core->position_ns[ch] = (int32_t)lim->neutral_us * 1000;
        }
        core->target_us[ch] = safe;
    }
    core->last_command_ms = core->now_ms;
    core->flags &= (uint8_t)~FK_FLAG_WATCHDOG;
    return FK_ERR_NONE;
}

static uint8_t handle_set_limits(fk_core_t *core, const uint8_t *p, uint16_t n) {
    if (n < 2) {
        return FK_ERR_LENGTH;
    }
    unsigned first = p[0], count = p[1];
    if (n != 2u + LIMIT_RECORD * count) {
        return FK_ERR_LENGTH;
    }
    if (first + count > core->channels) {
        return FK_ERR_CHANNEL;
    }
    for (unsigned i = 0; i < count; i++) {
        const uint8_t *r = p + 2 + LIMIT_RECORD * i;
        uint16_t lo = read_u16(r), hi = read_u16(r + 2), mid = read_u16(r + 4);
        if (lo < FK_PULSE_FLOOR_US || hi > FK_PULSE_CEILING_US || lo >= hi || mid < lo ||
            mid > hi) {
            return FK_ERR_LIMITS;
        }
    }
    for (unsigned i = 0; i < count; i++) {
        unsigned ch = first + i;
        const uint8_t *r = p + 2 + LIMIT_RECORD * i;
        fk_limits_t *lim = &core->limits[ch];
        lim->min_us = read_u16(r);
        lim->max_us = read_u16(r + 2);
        lim->neutral_us = read_u16(r + 4);
        lim->slew_us_per_s = read_u16(r + 6);
        core->configured[ch] = 1;
        if (core->active[ch]) {
            /* tighter limits apply at once: safety before smoothness */
            int32_t lo = (int32_t)lim->min_us * 1000, hi = (int32_t)lim->max_us * 1000;
            if (core->position_ns[ch] < lo) core->position_ns[ch] = lo;
            if (core->position_ns[ch] > hi) core->position_ns[ch] = hi;
            core->target_us[ch] = clamp_u16(core->target_us[ch], lim->min_us, lim->max_us);
        } else {
            core->target_us[ch] = lim->neutral_us;
        }
    }
    core->flags |= FK_FLAG_LIMITS;
    return FK_ERR_NONE;
}

void fk_core_estop(fk_core_t *core) {
    core->flags |= FK_FLAG_ESTOP;
    core->flags &= (uint8_t)~FK_FLAG_WATCHDOG;
    target_neutral(core);
}

/* Act on one complete, CRC-checked frame. */
static size_t handle_frame(fk_core_t *core, uint8_t *reply, size_t cap) {
    const uint8_t *f = core->frame;
    uint8_t type = f[3];
    uint16_t seq = read_u16(f + 4);
    uint16_t n = core->payload_length;
    const uint8_t *p = f + FK_HEADER_SIZE;
    uint8_t error = FK_ERR_NONE;

    switch (type) {
    case FK_MSG_HELLO: {
        if (n != 0) {
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
        uint8_t h[HELLO_REPLY_LENGTH];
        h[0] = FK_PROTOCOL_VERSION;
        h[1] = core->channels;
        h[2] = FK_FIRMWARE_MAJOR;
        h[3] = FK_FIRMWARE_MINOR;
        write_u16(h + 4, core->watchdog_ms);
        write_u16(h + 6, core->ease_ms);
        h[8] = FK_MAX_PAYLOAD;
        core->ack_seq = seq;
        bump(&core->frames_ok);
        core->last_error = FK_ERR_NONE;
        return fk_encode_frame(FK_MSG_HELLO_REPLY, seq, h, HELLO_REPLY_LENGTH, reply, cap);
    }
    case FK_MSG_SET_PULSES:
        error = handle_set_pulses(core, p, n);
        break;
    case FK_MSG_HEARTBEAT:
        if (n != 0) {
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
        core->last_command_ms = core->now_ms;
        break;
    case FK_MSG_SET_LIMITS:
        error = handle_set_limits(core, p, n);
        break;
    case FK_MSG_ESTOP:
        if (n != 1 || p[0] > 1) {
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
        if (p[0]) {
            fk_core_estop(core);
        } else {
            core->flags &= (uint8_t)~FK_FLAG_ESTOP;
            core->last_command_ms = core->now_ms;
        }
        break;
    case FK_MSG_CONFIG: {
        if (n != 4) {
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
        uint16_t watchdog = read_u16(p), ease = read_u16(p + 2);
        if (watchdog < 20 || watchdog > 10000 || ease > 10000) {
            return reject(core, FK_ERR_LIMITS, reply, cap);
        }
        core->watchdog_ms = watchdog;
        core->ease_ms = ease;
        break;
    }
    case FK_MSG_STATUS_REQUEST:
        if (n != 0) {
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
        break;
    default:
        return reject(core, FK_ERR_TYPE, reply, cap);
    }
    if (error != FK_ERR_NONE) {
        return reject(core, error, reply, cap);
    }
    core->ack_seq = seq;
    bump(&core->frames_ok);
    core->last_error = FK_ERR_NONE;
    return fk_core_status_frame(core, seq, reply, cap);
}

/* Parse one byte. Returns the length of a reply written to reply (0 for none); sets *rescan
 * when the frame collected so far was dropped (bad header or CRC) and the bytes after its
 * first sync byte must be looked at again for a frame that starts inside it. */
static size_t parse_byte(fk_core_t *core, uint8_t byte, uint8_t *reply, size_t cap, int *rescan) {
    switch (core->state) {
    case STATE_SYNC0:
        if (byte == FK_SYNC0) {
            core->frame[0] = byte;
            core->state = STATE_SYNC1;
        }
        return 0;
    case STATE_SYNC1:
        if (byte == FK_SYNC1) {
            core->frame[1] = byte;
            core->position = 2;
            core->state = STATE_BODY;
        } else if (byte != FK_SYNC0) {
            core->state = STATE_SYNC0;
        }
        return 0;
    default:
        break;
    }
    core->frame[core->position++] = byte;
    if (core->position == FK_HEADER_SIZE) {
        core->payload_length = read_u16(core->frame + 6);
        if (core->frame[2] != FK_PROTOCOL_VERSION) {
            core->state = STATE_SYNC0;
            *rescan = 1;
            return reject(core, FK_ERR_VERSION, reply, cap);
        }
        if (core->payload_length > FK_MAX_PAYLOAD) {
            core->state = STATE_SYNC0;
            *rescan = 1;
            return reject(core, FK_ERR_LENGTH, reply, cap);
        }
    }
    if (core->position < FK_HEADER_SIZE ||
        core->position < FK_HEADER_SIZE + core->payload_length + FK_CRC_SIZE) {
        return 0;
    }
    core->state = STATE_SYNC0;
    uint16_t body = (uint16_t)(FK_HEADER_SIZE - 2 + core->payload_length);
    uint16_t expected = read_u16(core->frame + FK_HEADER_SIZE + core->payload_length);
    if (fk_crc16(core->frame + 2, body) != expected) {
        bump(&core->crc_errors);
        core->last_error = FK_ERR_CRC;
        *rescan = 1;
        return 0; /* a corrupt frame is not answered: its seq cannot be trusted */
    }
    return handle_frame(core, reply, cap);
}

size_t fk_core_feed(fk_core_t *core, uint8_t byte, uint32_t now_ms, uint8_t *reply, size_t cap) {
    core->now_ms = now_ms;
    if (core->state != STATE_SYNC0 && now_ms - core->last_byte_ms > FK_FRAME_GAP_MS) {
        core->state = STATE_SYNC0; /* a frame left unfinished (a reconnect, a lost byte) */
    }
    core->last_byte_ms = now_ms;
    /* The bytes still to parse: this one, and those of a dropped frame after its first sync
     * byte (as the host parser does, so a corrupted length never swallows the frames behind
     * it). Each rescan re-parses fewer bytes than it drops, so FK_MAX_FRAME bytes suffice. */
    uint8_t queue[FK_MAX_FRAME];
    size_t head = 0, count = 1, written = 0;
    queue[0] = byte;
    while (head < count) {
        int rescan = 0;
        size_t n = parse_byte(core, queue[head++], reply + written, cap - written, &rescan);
        written += n;
        if (rescan) {
            size_t dropped = core->position > 1 ? (size_t)core->position - 1u : 0u;
            size_t rest = count - head;
            memmove(queue + dropped, queue + head, rest);
            memcpy(queue, core->frame + 1, dropped);
            head = 0;
            count = dropped + rest;
        }
    }
    return written;
}

void fk_core_tick(fk_core_t *core, uint32_t now_ms) {
    uint32_t elapsed = now_ms - core->last_tick_ms; /* wraps correctly */
    if (elapsed > 1000u) {
        elapsed = 1000u; /* a stalled loop must not turn into one huge step */
    }
    core->now_ms = now_ms;
    core->last_tick_ms = now_ms;
    int estop = (core->flags & FK_FLAG_ESTOP) != 0;
    int any_active = 0;
    for (unsigned ch = 0; ch < FK_MAX_CHANNELS; ch++) {
        any_active |= core->active[ch];
    }
    if (!estop && any_active && (uint32_t)(now_ms - core->last_command_ms) > core->watchdog_ms) {
        core->flags |= FK_FLAG_WATCHDOG;
        target_neutral(core);
    }
    int easing = (core->flags & (FK_FLAG_WATCHDOG | FK_FLAG_ESTOP)) != 0;
    for (unsigned ch = 0; ch < FK_MAX_CHANNELS; ch++) {
        if (!core->active[ch]) {
            continue;
        }
        const fk_limits_t *lim = &core->limits[ch];
        /* rates in 1e-3 us per ms (numerically equal to us per s) */
        int64_t rate = lim->slew_us_per_s ? (int64_t)lim->slew_us_per_s : -1;
        if (easing) {
            int64_t ease = core->ease_ms
                               ? ((int64_t)(lim->max_us - lim->min_us) * 1000) / core->ease_ms
                               : -1;
            if (ease > 0 && (rate < 0 || ease < rate)) {
                rate = ease;
            }
        }
        int32_t target = (int32_t)core->target_us[ch] * 1000;
        int32_t delta = target - core->position_ns[ch];
        if (rate >= 0) {
            int64_t step = rate * (int64_t)elapsed;
            if (delta > step) delta = (int32_t)step;
            if (delta < -step) delta = (int32_t)-step;
        }
        core->position_ns[ch] += delta;
    }
}

uint16_t fk_pulse_ticks(uint16_t pulse_us, uint16_t min_us, uint16_t max_us,
                        uint32_t oscillator_hz, uint8_t prescale) {
    if (pulse_us == 0 || oscillator_hz == 0) {
        return 0;
    }
    /* One tick is (prescale + 1) / oscillator_hz seconds: ticks = us * osc / (1e6 (p + 1)),
     * in exact integer arithmetic. */
    uint64_t per_tick = 1000000ull * ((uint64_t)prescale + 1u);
    uint64_t lo = ((uint64_t)min_us * oscillator_hz + per_tick - 1u) / per_tick; /* ceil */
    uint64_t hi = ((uint64_t)max_us * oscillator_hz) / per_tick;                 /* floor */
    if (lo > hi || hi > 4095u) {
        return 0; /* no tick lies within the limits: leave the channel undriven */
    }
    uint64_t ticks = ((uint64_t)pulse_us * oscillator_hz + per_tick / 2u) / per_tick;
    if (ticks < lo) ticks = lo;
    if (ticks > hi) ticks = hi;
    return (uint16_t)ticks;
}

uint16_t fk_core_output_ticks(const fk_core_t *core, unsigned channel, uint32_t oscillator_hz,
                              uint8_t prescale) {
    uint16_t us = fk_core_output_us(core, channel);
    if (us == 0) {
        return 0;
    }
    const fk_limits_t *lim = &core->limits[channel];
    uint16_t lo = lim->min_us > FK_PULSE_FLOOR_US ? lim->min_us : (uint16_t)FK_PULSE_FLOOR_US;
    uint16_t hi = lim->max_us < FK_PULSE_CEILING_US ? lim->max_us : (uint16_t)FK_PULSE_CEILING_US;
    return fk_pulse_ticks(us, lo, hi, oscillator_hz, prescale);
}

uint16_t fk_core_output_us(const fk_core_t *core, unsigned channel) {
    if (channel >= core->channels || !core->active[channel]) {
        return 0;
    }
    const fk_limits_t *lim = &core->limits[channel];
    int32_t us = (core->position_ns[channel] + 500) / 1000;
    if (us < lim->min_us) us = lim->min_us;
    if (us > lim->max_us) us = lim->max_us;
    if (us < (int32_t)FK_PULSE_FLOOR_US) us = FK_PULSE_FLOOR_US;
    if (us > (int32_t)FK_PULSE_CEILING_US) us = FK_PULSE_CEILING_US;
    return (uint16_t)us;
}
