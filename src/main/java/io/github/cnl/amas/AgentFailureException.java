package io.github.cnl.amas;

/**
 * Thrown by {@link Amas#cycle()} when one or more agents threw during a cycle: the message names
 * the failing agents, the first failure is the cause and the others are suppressed.
 *
 * <p><b>Not part of the stable API</b> (README, "Stable API"): a learner's agents do not throw, so a
 * user sees it only for a defect of cnl.
 */
public final class AgentFailureException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    AgentFailureException(String message, Throwable cause) {
        super(message, cause);
    }
}
