package io.github.cnl.amas;

/** How the agents activated in a cycle run their two phases. */
public enum ExecutionPolicy {
    /** Each agent perceives, decides and acts before the next one starts. */
    ONE_PHASE,
    /** Every activated agent perceives before any decides and acts (AMAK's default). */
    TWO_PHASES
}
