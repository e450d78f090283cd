#include <simox/plugins/coin/coin_runtime.hpp>

#include <Inventor/SoDB.h>

namespace simox::coin
{

std::mutex& coinMutex()
{
    static std::mutex mutex;
    return mutex;
}

void initializeCoin()
{
    static std::once_flag once;
    std::call_once(once,
                   []
                   {
                       // Another library of the process (a viewer linking Coin itself) may have
                       // done it.
                       if (!SoDB::isInitialized())
                           SoDB::init();
                   });
}

} // namespace simox::coin
