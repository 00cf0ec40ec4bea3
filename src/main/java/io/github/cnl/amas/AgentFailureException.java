package io.github.cnl.amas;

/**
 * Thrown by {@link Amas#cycle()} when one or more agents threw during a cycle: the message names
 * the failing agents, the first failure is the cause and the others are suppressed.
 */
public final class AgentFailureException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    AgentFailureException(String message, Throwable cause) {
        super(message, cause);
    }
}
