package org.netconsole.core.msg;

/**
 * A payload or line that does not fit its layout. Thrown only inside the codec, which turns it
 * into a {@link Message.Malformed}: callers of {@link MessageCodec#decode} never see it.
 */
public final class MalformedException extends IllegalArgumentException {
    public MalformedException(String message) {
        super(message);
    }
}
