package io.github.cnl.amas;

/**
 * How the agents activated in a cycle run their two phases.
 *
 * <p><b>Not part of the stable API</b>: public only because the learner ({@code io.github.cnl.core})
 * builds on it; a user of cnl never needs it, and it may change in any release (README, "Stable API").
 */
public enum ExecutionPolicy {
    /** Each agent perceives, decides and acts before the next one starts. */
    ONE_PHASE,
    /** Every activated agent perceives before any decides and acts (AMAK's default). */
    TWO_PHASES
}
